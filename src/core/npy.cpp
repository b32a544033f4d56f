#include "reliefseg/core/npy.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"

namespace reliefseg {

void write_npy(const std::filesystem::path& path, const Eigen::MatrixXd& values) {
  std::string header =
      fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}), }}", values.rows(),
                  values.cols());
  // Magic, version 1.0, header length; the header is padded with spaces to a multiple of 64
  // bytes and ends with a newline.
  const std::size_t preamble = 10;
  header.append(64 - (preamble + header.size() + 1) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(char(header.size() & 0xff));
  out.push_back(char(header.size() >> 8));
  out += header;
  const std::size_t start = out.size();
  out.resize(start + 4 * std::size_t(values.size()));
  char* data = out.data() + start;
  for (Eigen::Index r = 0; r < values.rows(); ++r) {
    for (Eigen::Index c = 0; c < values.cols(); ++c, data += 4) {
      const float x = float(values(r, c));
      std::memcpy(data, &x, 4);  // every supported host is little endian
    }
  }
  write_file_atomically(path, out);
}

namespace {

InvalidInput npy_fault(std::string_view name, std::string_view what) {
  return InvalidInput(fmt::format("{}: not a readable .npy file: {}", name, what));
}

/// The header of a `.npy` file: a Python dictionary literal, read without evaluating it.
class NpyHeader {
 public:
  NpyHeader(std::string_view text, std::string_view name) : text_(text), name_(name) {}

  InvalidInput fault(std::string_view what) const { return npy_fault(name_, what); }

  /// The text after `'key':` (either quotes, spaces allowed), or a fault naming the key.
  std::string_view value(std::string_view key) const {
    for (const char quote : {'\'', '"'}) {
      const std::string quoted = fmt::format("{0}{1}{0}", quote, key);
      const std::size_t at = text_.find(quoted);
      if (at == std::string_view::npos) continue;
      std::string_view rest = skip_spaces(text_.substr(at + quoted.size()));
      if (rest.empty() || rest.front() != ':') break;
      return skip_spaces(rest.substr(1));
    }
    throw fault(fmt::format("a header without {}", key));
  }

  /// 'descr': a quoted type string such as '<f4'.
  std::string_view descr() const {
    const std::string_view v = value("descr");
    const char quote = v.empty() ? 0 : v.front();
    const std::size_t end = quote == '\'' || quote == '"' ? v.find(quote, 1) : v.npos;
    if (end == v.npos) throw fault("a descr that is not a quoted string");
    return v.substr(1, end - 1);
  }

  bool fortran_order() const {
    const std::string_view v = value("fortran_order");
    if (v.starts_with("True")) return true;
    if (v.starts_with("False")) return false;
    throw fault("a fortran_order that is neither True nor False");
  }

  /// 'shape': a tuple of up to two sizes, each at most 2^31.
  std::vector<std::size_t> shape() const {
    std::string_view v = value("shape");
    const std::size_t close = v.find(')');
    if (v.empty() || v.front() != '(' || close == v.npos) throw fault("a shape that is no tuple");
    const std::string_view list = v.substr(1, close - 1);
    const auto bad = [&] {
      return fault(fmt::format("shape ({}): one or two sizes of at most 2^31", list));
    };
    std::vector<std::size_t> dims;
    std::string_view rest = skip_spaces(list);
    while (!rest.empty()) {
      std::size_t size = 0, digits = 0;
      for (; digits < rest.size() && rest[digits] >= '0' && rest[digits] <= '9'; ++digits) {
        size = size * 10 + std::size_t(rest[digits] - '0');
        if (size > (std::size_t(1) << 31)) throw bad();
      }
      if (digits == 0 || dims.size() == 2) throw bad();
      dims.push_back(size);
      rest = skip_spaces(rest.substr(digits));
      if (rest.empty()) break;
      if (rest.front() != ',') throw bad();
      rest = skip_spaces(rest.substr(1));
    }
    if (dims.empty()) throw bad();
    return dims;
  }

 private:
  static std::string_view skip_spaces(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    return s;
  }

  std::string_view text_, name_;
};

}  // namespace

Eigen::MatrixXd parse_npy(std::string_view bytes, std::string_view name) {
  if (bytes.size() < 10 || !bytes.starts_with("\x93NUMPY")) throw npy_fault(name, "no NumPy magic");
  const int major = std::uint8_t(bytes[6]);
  std::size_t length = 0, preamble = 10;
  if (major == 1) {
    length = std::uint8_t(bytes[8]) | std::size_t(std::uint8_t(bytes[9])) << 8;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw npy_fault(name, "a truncated header");
    for (int k = 3; k >= 0; --k) length = length << 8 | std::uint8_t(bytes[8 + std::size_t(k)]);
    preamble = 12;
  } else {
    throw npy_fault(name, fmt::format("format version {}", major));
  }
  constexpr std::size_t kMaxHeader = 10000;  // numpy.lib.format's max_header_size
  if (length > kMaxHeader) {
    throw npy_fault(
        name, fmt::format("a header of {} bytes (NumPy reads at most {})", length, kMaxHeader));
  }
  if (bytes.size() < preamble + length) throw npy_fault(name, "a truncated header");
  const NpyHeader header(bytes.substr(preamble, length), name);
  const std::string_view descr = header.descr();
  const bool fortran = header.fortran_order();
  const std::vector<std::size_t> dims = header.shape();
  const std::string_view type =
      descr.empty() || descr.find_first_of("<|=") != 0 ? descr : descr.substr(1);
  if (type != "f4" && type != "f8") {
    throw header.fault(fmt::format("type {} (float32 or float64 little-endian only)", descr));
  }
  if (fortran) throw header.fault("Fortran order");
  const std::size_t rows = dims[0], cols = dims.size() == 2 ? dims[1] : 1;
  const std::size_t width = type == "f4" ? 4 : 8;
  const std::size_t data_bytes = bytes.size() - preamble - length;
  if ((cols != 0 && rows > data_bytes / width / cols) || data_bytes != rows * cols * width) {
    throw header.fault(fmt::format("{} bytes of data for {} rows of {} float{}", data_bytes, rows,
                                   cols, 8 * width));
  }
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  const char* data = bytes.data() + preamble + length;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c, data += width) {
      if (width == 4) {
        float x;
        std::memcpy(&x, data, 4);
        out(Eigen::Index(r), Eigen::Index(c)) = x;
      } else {
        double x;
        std::memcpy(&x, data, 8);
        out(Eigen::Index(r), Eigen::Index(c)) = x;
      }
    }
  }
  return out;
}

Eigen::MatrixXd read_npy(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot be opened", path.string()));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(fmt::format("{}: cannot be read", path.string()));
  return parse_npy(bytes, path.string());
}

}  // namespace reliefseg
