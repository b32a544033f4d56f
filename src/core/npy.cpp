#include "reliefseg/core/npy.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>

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

Eigen::MatrixXd read_npy(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot be opened", path.string()));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(fmt::format("{}: cannot be read", path.string()));
  const auto fault = [&](const std::string& what) {
    return InvalidInput(fmt::format("{}: not a readable .npy file: {}", path.string(), what));
  };
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) throw fault("no NumPy magic");
  const int major = std::uint8_t(bytes[6]);
  std::size_t length = 0, preamble = 10;
  if (major == 1) {
    length = std::uint8_t(bytes[8]) | std::size_t(std::uint8_t(bytes[9])) << 8;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw fault("a truncated header");
    for (int k = 3; k >= 0; --k) length = length << 8 | std::uint8_t(bytes[8 + k]);
    preamble = 12;
  } else {
    throw fault(fmt::format("format version {}", major));
  }
  if (bytes.size() < preamble + length) throw fault("a truncated header");
  const std::string header = bytes.substr(preamble, length);
  std::smatch descr, order, shape;
  if (!std::regex_search(header, descr, std::regex(R"('descr'\s*:\s*'([<>|=]?)([fi])(\d+)')")) ||
      !std::regex_search(header, order, std::regex(R"('fortran_order'\s*:\s*(True|False))")) ||
      !std::regex_search(header, shape, std::regex(R"('shape'\s*:\s*\(([^)]*)\))"))) {
    throw fault("a header without descr, fortran_order or shape");
  }
  if (descr[1] == ">" || descr[2] != "f" || (descr[3] != "4" && descr[3] != "8")) {
    throw fault(fmt::format("type {}{}{} (float32 or float64 little-endian only)", descr[1].str(),
                            descr[2].str(), descr[3].str()));
  }
  if (order[1] == "True") throw fault("Fortran order");
  std::vector<std::size_t> dims;
  const std::string list = shape[1];
  const std::regex number(R"(\s*(\d+)\s*(,|$))");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), number);
       it != std::sregex_iterator(); ++it) {
    dims.push_back(std::stoull((*it)[1].str()));
  }
  if (dims.empty() || dims.size() > 2 || dims[0] > (std::size_t(1) << 31) ||
      (dims.size() == 2 && dims[1] > (std::size_t(1) << 31))) {
    throw fault(fmt::format("shape ({}): one or two dimensions", list));
  }
  const std::size_t rows = dims[0], cols = dims.size() == 2 ? dims[1] : 1;
  const std::size_t width = descr[3] == "4" ? 4 : 8;
  const std::size_t data_bytes = bytes.size() - preamble - length;
  if ((cols != 0 && rows > data_bytes / width / cols) || data_bytes != rows * cols * width) {
    throw fault(fmt::format("{} bytes of data for shape ({})", data_bytes, list));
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

}  // namespace reliefseg
