#include <vector>

#include "readers.h"
#include "text_reader.h"

namespace reliefseg::io_detail {

namespace {

/// The vertex part of an `f` corner ("7", "7/2", "7//3", "-1/2/3") as a 0-based index.
Index corner_index(std::string_view token, std::size_t n_vertices, TextReader& reader) {
  const std::string_view vertex = token.substr(0, token.find('/'));
  std::int64_t v = 0;
  if (!parse_number(vertex, v) || v == 0) {
    reader.fail(fmt::format("invalid face corner '{}'", token));
  }
  if (v < 0) {
    v += std::int64_t(n_vertices);
    if (v < 0) reader.fail(fmt::format("relative index '{}' before the first vertex", token));
    return Index(v);
  }
  if (v > std::int64_t(kInvalidIndex) - 1) reader.fail(fmt::format("index '{}' too large", token));
  return Index(v - 1);
}

}  // namespace

PolygonSoup parse_obj(std::string_view data, std::string_view name) {
  TextReader reader(data, name);
  PolygonSoup soup;
  std::vector<Index> face;
  std::string_view line;
  std::int64_t largest = -1;  // largest index seen, checked once every vertex is read
  std::size_t largest_line = 0;
  while (reader.next_line(line)) {
    Tokens tokens(line);
    std::string_view keyword;
    if (!tokens.next(keyword)) continue;
    if (keyword == "v") {
      Vec3 p;
      std::string_view token;
      for (int k = 0; k < 3; ++k) {
        if (!tokens.next(token) || !parse_number(token, p[k])) {
          reader.fail("vertex: expected 3 coordinates");
        }
      }
      soup.points.push_back(p);
    } else if (keyword == "f") {
      face.clear();
      std::string_view token;
      while (tokens.next(token)) {
        if (face.size() == kMaxFaceVertices) reader.fail("face has too many vertices");
        face.push_back(corner_index(token, soup.points.size(), reader));
        if (std::int64_t(face.back()) >= largest) {
          largest = face.back();
          largest_line = reader.line_number();
        }
      }
      soup.add_face(face);
    }
    // Texture coordinates, normals, groups, materials, lines and points are not needed.
  }
  if (largest >= std::int64_t(soup.points.size())) {
    throw InvalidInput(fmt::format("{}:{}: vertex index {} out of range (the file has {} vertices)",
                                   name, largest_line, largest + 1, soup.points.size()));
  }
  return soup;
}

}  // namespace reliefseg::io_detail
