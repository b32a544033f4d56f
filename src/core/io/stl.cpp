#include <array>
#include <cstring>
#include <vector>

#include "readers.h"
#include "text_reader.h"
#include "welder.h"

namespace reliefseg::io_detail {

namespace {

PolygonSoup parse_binary(std::string_view data, std::string_view name) {
  if (data.size() < 84) {
    throw InvalidInput(
        fmt::format("{}: byte {}: binary STL shorter than its 84-byte header", name, data.size()));
  }
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);  // STL is little endian, as is every supported host
  if (84 + 50 * std::uint64_t(n) > data.size()) {
    throw InvalidInput(fmt::format("{}: byte {}: binary STL claims {} triangles but holds only {}",
                                   name, data.size(), n, (data.size() - 84) / 50));
  }
  PolygonSoup soup;
  soup.indices.reserve(3 * std::size_t(n));
  soup.face_offsets.reserve(std::size_t(n) + 1);
  Welder welder(soup);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* record = data.data() + 84 + 50 * std::size_t(t);
    float values[9];
    std::memcpy(values, record + 12, sizeof(values));  // after the facet normal
    std::array<Index, 3> face;
    for (int c = 0; c < 3; ++c) {
      face[c] = welder.vertex(Vec3(values[3 * c], values[3 * c + 1], values[3 * c + 2]));
    }
    soup.add_face(face);
  }
  welder.finish();
  return soup;
}

PolygonSoup parse_ascii(std::string_view data, std::string_view name) {
  TextReader reader(data, name);
  PolygonSoup soup;
  Welder welder(soup);
  std::vector<Index> face;
  bool in_loop = false, ended = false;  // ended: by 'endsolid', as a complete file is
  std::string_view line;
  while (reader.next_line(line)) {
    Tokens tokens(line);
    std::string_view keyword;
    if (!tokens.next(keyword)) continue;
    if (keyword == "outer") {
      if (in_loop) reader.fail("'outer loop' inside a loop");
      in_loop = true;
      face.clear();
    } else if (keyword == "vertex") {
      if (!in_loop) reader.fail("'vertex' outside 'outer loop'");
      if (face.size() == kMaxFaceVertices) reader.fail("facet has too many vertices");
      Vec3 p;
      std::string_view token;
      for (int k = 0; k < 3; ++k) {
        if (!tokens.next(token) || !parse_number(token, p[k])) {
          reader.fail("vertex: expected 3 coordinates");
        }
      }
      face.push_back(welder.vertex(p));
    } else if (keyword == "endloop") {
      if (!in_loop) reader.fail("'endloop' without 'outer loop'");
      in_loop = false;
      soup.add_face(face);
    } else if (keyword == "solid" || keyword == "endsolid") {
      ended = keyword == "endsolid";
    } else if (keyword != "facet" && keyword != "endfacet") {
      reader.fail(fmt::format("unexpected '{}' in ascii STL", keyword));
    }
  }
  if (in_loop) reader.fail("file ends inside a facet");
  if (!ended) reader.fail("file ends without 'endsolid' (truncated?)");
  welder.finish();
  return soup;
}

}  // namespace

PolygonSoup parse_stl(std::string_view data, std::string_view name) {
  // Some binary files start with "solid" too: the size formula tells them apart.
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (84 + 50 * std::uint64_t(n) == data.size()) return parse_binary(data, name);
  }
  std::size_t start = 0;
  while (start < data.size() && (is_space(data[start]) || data[start] == '\n')) ++start;
  if (data.substr(start, 5) == "solid") return parse_ascii(data, name);
  return parse_binary(data, name);
}

}  // namespace reliefseg::io_detail
