#include <bit>
#include <cstring>
#include <optional>
#include <vector>

#include "detail/huge_pages.h"
#include "readers.h"
#include "text_reader.h"

namespace reliefseg::io_detail {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Encoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

std::optional<PlyType> parse_type(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::Int8;
  if (name == "uchar" || name == "uint8") return PlyType::UInt8;
  if (name == "short" || name == "int16") return PlyType::Int16;
  if (name == "ushort" || name == "uint16") return PlyType::UInt16;
  if (name == "int" || name == "int32") return PlyType::Int32;
  if (name == "uint" || name == "uint32") return PlyType::UInt32;
  if (name == "float" || name == "float32") return PlyType::Float32;
  if (name == "double" || name == "float64") return PlyType::Float64;
  return std::nullopt;
}

std::size_t type_size(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

bool is_integer(PlyType type) {
  return type != PlyType::Float32 && type != PlyType::Float64;
}

struct Property {
  std::string name;
  PlyType type = PlyType::Float32;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;

  /// Bytes of a binary record without lists, or the least a record with lists takes.
  std::size_t min_binary_size() const {
    std::size_t size = 0;
    for (const Property& p : properties) size += type_size(p.is_list ? p.count_type : p.type);
    return size;
  }
  bool has_lists() const {
    for (const Property& p : properties) {
      if (p.is_list) return true;
    }
    return false;
  }
  int find(std::string_view property) const {
    for (std::size_t i = 0; i < properties.size(); ++i) {
      if (properties[i].name == property) return int(i);
    }
    return -1;
  }
};

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t data_start = 0;
};

Header parse_header(TextReader& reader) {
  std::string_view line;
  if (!reader.next_line(line) || line != "ply") reader.fail("not a PLY file (no 'ply' magic line)");
  Header header;
  bool has_format = false;
  while (true) {
    if (!reader.next_line(line)) reader.fail("header has no 'end_header'");
    Tokens tokens(line);
    std::string_view keyword, a, b, c, d;
    if (!tokens.next(keyword)) continue;
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      tokens.next(a);
      if (a == "ascii")
        header.encoding = Encoding::Ascii;
      else if (a == "binary_little_endian")
        header.encoding = Encoding::BinaryLittleEndian;
      else if (a == "binary_big_endian")
        header.encoding = Encoding::BinaryBigEndian;
      else
        reader.fail(fmt::format("unknown format '{}'", a));
      has_format = true;
    } else if (keyword == "element") {
      Element element;
      std::int64_t count = -1;
      if (!tokens.next(a) || !tokens.next(b) || !parse_number(b, count) || count < 0) {
        reader.fail("malformed element line");
      }
      element.name = std::string(a);
      element.count = std::uint64_t(count);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) reader.fail("property before any element");
      Property property;
      if (!tokens.next(a)) reader.fail("malformed property line");
      if (a == "list") {
        const auto count_type = tokens.next(b) ? parse_type(b) : std::nullopt;
        const auto type = tokens.next(c) ? parse_type(c) : std::nullopt;
        if (!count_type || !type || !tokens.next(d)) reader.fail("malformed list property");
        if (!is_integer(*count_type)) reader.fail("list count type must be an integer type");
        property = {std::string(d), *type, true, *count_type};
      } else {
        const auto type = parse_type(a);
        if (!type || !tokens.next(b)) reader.fail(fmt::format("malformed property '{}'", line));
        property = {std::string(b), *type, false, PlyType::UInt8};
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      reader.fail(fmt::format("unknown header keyword '{}'", keyword));
    }
  }
  if (!has_format) reader.fail("header has no 'format' line");
  header.data_start = reader.position();
  return header;
}

/// Binary data access with the byte offset for messages.
class ByteReader {
 public:
  ByteReader(std::string_view data, std::size_t pos, bool big_endian, std::string_view name)
      : data_(data),
        pos_(pos),
        swap_(big_endian != (std::endian::native == std::endian::big)),
        name_(name) {}

  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t position() const { return pos_; }

  [[noreturn]] void fail(std::string_view message) const {
    throw InvalidInput(fmt::format("{}: byte {}: {}", name_, pos_, message));
  }

  void need(std::size_t bytes) const {
    if (bytes > remaining()) fail("unexpected end of file");
  }
  void skip(std::size_t bytes) {
    need(bytes);
    pos_ += bytes;
  }

  /// A value of any type as `Out`; integer lists only ever use integer types (checked when
  /// the header is read).
  template <class Out>
  Out read_as(PlyType type) {
    switch (type) {
      case PlyType::Int8:
        return Out(read<std::int8_t>());
      case PlyType::UInt8:
        return Out(read<std::uint8_t>());
      case PlyType::Int16:
        return Out(read<std::int16_t>());
      case PlyType::UInt16:
        return Out(read<std::uint16_t>());
      case PlyType::Int32:
        return Out(read<std::int32_t>());
      case PlyType::UInt32:
        return Out(read<std::uint32_t>());
      case PlyType::Float32:
        return Out(read<float>());
      case PlyType::Float64:
        return Out(read<double>());
    }
    return Out(0);
  }
  std::int64_t read_integer(PlyType type) {
    if (!is_integer(type)) fail("integer expected");
    return read_as<std::int64_t>(type);
  }

  template <class T>
  T read() {
    need(sizeof(T));
    T value;
    if (swap_) {
      char bytes[sizeof(T)];
      for (std::size_t i = 0; i < sizeof(T); ++i) bytes[i] = data_[pos_ + sizeof(T) - 1 - i];
      std::memcpy(&value, bytes, sizeof(T));
    } else {
      std::memcpy(&value, data_.data() + pos_, sizeof(T));
    }
    pos_ += sizeof(T);
    return value;
  }

 private:
  std::string_view data_;
  std::size_t pos_;
  bool swap_;
  std::string name_;
};

/// What a reader needs of the vertex and face elements.
struct Layout {
  int x = -1, y = -1, z = -1;  // property indices in the vertex element
  int indices = -1;            // the list property of the face element
};

Layout find_layout(const Header& header, TextReader& reader) {
  Layout layout;
  for (const Element& element : header.elements) {
    if (element.name == "vertex") {
      layout.x = element.find("x");
      layout.y = element.find("y");
      layout.z = element.find("z");
      if (layout.x < 0 || layout.y < 0 || layout.z < 0) {
        reader.fail("vertex element lacks x, y or z");
      }
      for (int i : {layout.x, layout.y, layout.z}) {
        if (element.properties[i].is_list) reader.fail("vertex coordinates must not be lists");
      }
    } else if (element.name == "face") {
      layout.indices = element.find("vertex_indices");
      if (layout.indices < 0) layout.indices = element.find("vertex_index");
      if (layout.indices < 0) reader.fail("face element lacks vertex_indices");
      const Property& p = element.properties[layout.indices];
      if (!p.is_list || !is_integer(p.type)) {
        reader.fail("vertex_indices must be a list of integers");
      }
    }
  }
  return layout;
}

/// Refuses counts the data cannot hold, before anything is allocated.
void check_sizes(const Header& header, std::size_t available, TextReader& reader) {
  double needed = 0;
  for (const Element& element : header.elements) {
    if (element.count > 0 && element.properties.empty()) {
      reader.fail(fmt::format("element '{}' has {} records but no properties", element.name,
                              element.count));
    }
    // An ascii value takes at least 2 bytes (a digit and a separator).
    const double record = header.encoding == Encoding::Ascii
                              ? 2.0 * double(element.properties.size())
                              : double(element.min_binary_size());
    needed += record * double(element.count);
  }
  if (needed > double(available)) {
    reader.fail(
        fmt::format("header claims more records than the {} bytes of data can hold "
                    "(truncated file?)",
                    available));
  }
}

void add_index(PolygonSoup& soup, std::int64_t v, std::uint64_t n_vertices, auto&& fail) {
  if (v < 0 || std::uint64_t(v) >= n_vertices) {
    fail(fmt::format("vertex index {} out of range [0, {})", v, n_vertices));
  }
  soup.indices.push_back(Index(v));
}

/// Sizes the soup for an element before its records are read; an index takes at least a byte
/// of the file, which bounds what is reserved for the indices.
void prepare(PolygonSoup& soup, const Element& element, std::size_t file_size) {
  if (element.name == "vertex") {
    detail::reserve_huge(soup.points, element.count);
    soup.points.resize(element.count);
  } else if (element.name == "face") {
    detail::reserve_huge(soup.face_offsets, element.count + 1);
    detail::reserve_huge(soup.indices, std::min<std::size_t>(3 * element.count, file_size));
  }
}

void read_binary(const Header& header, const Layout& layout, std::string_view data,
                 std::string_view name, PolygonSoup& soup) {
  const std::size_t data_size = data.size();
  ByteReader in(data, header.data_start, header.encoding == Encoding::BinaryBigEndian, name);
  std::uint64_t n_vertices = 0;
  auto fail = [&](const std::string& message) { in.fail(message); };
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex", is_face = element.name == "face";
    if (is_vertex) n_vertices = element.count;
    prepare(soup, element, data_size);
    if (!is_vertex && !is_face && !element.has_lists()) {
      in.need(element.count * element.min_binary_size());
      in.skip(element.count * element.min_binary_size());
      continue;
    }
    for (std::uint64_t r = 0; r < element.count; ++r) {
      for (int p = 0; p < int(element.properties.size()); ++p) {
        const Property& property = element.properties[p];
        if (property.is_list) {
          const std::int64_t count = in.read_integer(property.count_type);
          if (count < 0 || std::size_t(count) > kMaxFaceVertices) {
            in.fail(fmt::format("invalid list length {}", count));
          }
          if (is_face && p == layout.indices) {
            for (std::int64_t k = 0; k < count; ++k) {
              add_index(soup, in.read_integer(property.type), n_vertices, fail);
            }
            soup.face_offsets.push_back(soup.indices.size());
          } else {
            in.skip(std::size_t(count) * type_size(property.type));
          }
        } else if (is_vertex && (p == layout.x || p == layout.y || p == layout.z)) {
          const int axis = p == layout.x ? 0 : p == layout.y ? 1 : 2;
          soup.points[r][axis] = in.read_as<double>(property.type);
        } else {
          in.skip(type_size(property.type));
        }
      }
    }
  }
}

void read_ascii(const Header& header, const Layout& layout, TextReader& reader, PolygonSoup& soup) {
  const std::size_t data_size = reader.remaining_bytes();
  std::uint64_t n_vertices = 0;
  auto fail = [&](const std::string& message) { reader.fail(message); };
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex", is_face = element.name == "face";
    if (is_vertex) n_vertices = element.count;
    prepare(soup, element, data_size);
    for (std::uint64_t r = 0; r < element.count; ++r) {
      std::string_view line;
      if (!reader.next_line(line)) {
        reader.fail(
            fmt::format("file ends after {} of {} '{}' records", r, element.count, element.name));
      }
      // A record starts on a new line and may go on over the next ones (the format allows
      // any whitespace between values).
      Tokens line_tokens(line);
      std::string_view token;
      const auto next_token = [&](std::string_view& t) {
        while (!line_tokens.next(t)) {
          if (!reader.next_line(line)) return false;
          line_tokens = Tokens(line);
        }
        return true;
      };
      auto next_number = [&]() {
        double value = 0;
        if (!next_token(token) || !parse_number(token, value)) {
          reader.fail(fmt::format("'{}' record {}: expected a number", element.name, r));
        }
        return value;
      };
      for (int p = 0; p < int(element.properties.size()); ++p) {
        const Property& property = element.properties[p];
        if (!property.is_list) {
          const double value = next_number();
          if (is_vertex && (p == layout.x || p == layout.y || p == layout.z)) {
            soup.points[r][p == layout.x ? 0 : p == layout.y ? 1 : 2] = value;
          }
          continue;
        }
        const double count = next_number();
        if (!(count >= 0 && count <= double(kMaxFaceVertices)) || count != std::int64_t(count)) {
          reader.fail(fmt::format("invalid list length '{}'", token));
        }
        const bool keep = is_face && p == layout.indices;
        for (std::int64_t k = 0; k < std::int64_t(count); ++k) {
          if (!keep) {
            next_number();
            continue;
          }
          std::int64_t v = 0;
          if (!next_token(token) || !parse_number(token, v)) {
            reader.fail(fmt::format("'{}' record {}: expected a vertex index", element.name, r));
          }
          add_index(soup, v, n_vertices, fail);
        }
        if (keep) soup.face_offsets.push_back(soup.indices.size());
      }
    }
  }
}

}  // namespace

PolygonSoup parse_ply(std::string_view data, std::string_view name) {
  TextReader reader(data, name);
  const Header header = parse_header(reader);
  const Layout layout = find_layout(header, reader);
  check_sizes(header, data.size() - header.data_start, reader);
  PolygonSoup soup;
  if (header.encoding == Encoding::Ascii) {
    read_ascii(header, layout, reader, soup);
  } else {
    read_binary(header, layout, data, name, soup);
  }
  return soup;
}

}  // namespace reliefseg::io_detail
