#include <vector>

#include "readers.h"
#include "text_reader.h"

namespace reliefseg::io_detail {

namespace {

/// Reads up to `n` integers from the tokens; false if a token is not an integer.
bool read_counts(Tokens& tokens, std::int64_t* counts, int n, int& found) {
  std::string_view token;
  for (found = 0; found < n && tokens.next(token); ++found) {
    if (!parse_number(token, counts[found])) return false;
  }
  return true;
}

}  // namespace

PolygonSoup parse_off(std::string_view data, std::string_view name) {
  TextReader reader(data, name);
  std::string_view line;
  if (!next_content_line(reader, line)) reader.fail("empty file, expected an OFF header");
  Tokens header(line);
  std::string_view keyword;
  header.next(keyword);
  // OFF, and the [ST][C][N]OFF variants whose extra vertex values are ignored; 4OFF and nOFF
  // have vertices of other dimensions.
  const bool off = keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF";
  const std::string_view prefix = off ? keyword.substr(0, keyword.size() - 3) : keyword;
  if (off &&
      (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)) {
    reader.fail(fmt::format("'{}': OFF files of 4 or n dimensions are not supported", keyword));
  }
  if (!off || !(prefix.empty() || prefix == "C" || prefix == "N" || prefix == "CN" ||
                prefix == "ST" || prefix == "STC" || prefix == "STN" || prefix == "STCN")) {
    reader.fail(fmt::format("expected 'OFF' header, found '{}'", keyword));
  }
  std::int64_t counts[3] = {0, 0, 0};
  int found = 0;
  if (!read_counts(header, counts, 3, found)) reader.fail("malformed vertex/face counts");
  if (found == 0) {
    if (!next_content_line(reader, line)) reader.fail("missing vertex/face counts");
    Tokens tokens(line);
    if (!read_counts(tokens, counts, 3, found) || found < 2) {
      reader.fail("malformed vertex/face counts");
    }
  } else if (found < 2) {
    reader.fail("malformed vertex/face counts");
  }
  const std::int64_t n_vertices = counts[0], n_faces = counts[1];
  if (n_vertices < 0 || n_faces < 0) reader.fail("negative vertex or face count");
  // Every vertex line takes at least 6 bytes ("0 0 0\n") and every face line 2 ("0\n"); the
  // last line may lack its newline.
  const double needed = 6.0 * double(n_vertices) + 2.0 * double(n_faces) - 1;
  if (needed > double(reader.remaining_bytes())) {
    reader.fail(
        fmt::format("header claims {} vertices and {} faces, more than the {} bytes left "
                    "can hold (truncated file?)",
                    n_vertices, n_faces, reader.remaining_bytes()));
  }
  PolygonSoup soup;
  soup.points.reserve(std::size_t(n_vertices));
  for (std::int64_t i = 0; i < n_vertices; ++i) {
    if (!next_content_line(reader, line)) {
      reader.fail(fmt::format("file ends after {} of {} vertices", i, n_vertices));
    }
    Tokens tokens(line);
    Vec3 p;
    std::string_view token;
    for (int k = 0; k < 3; ++k) {
      if (!tokens.next(token) || !parse_number(token, p[k])) {
        reader.fail(fmt::format("vertex {}: expected 3 coordinates", i));
      }
    }
    soup.points.push_back(p);
  }
  soup.face_offsets.reserve(std::size_t(n_faces) + 1);
  soup.indices.reserve(3 * std::size_t(n_faces));
  std::vector<Index> face;
  for (std::int64_t f = 0; f < n_faces; ++f) {
    if (!next_content_line(reader, line)) {
      reader.fail(fmt::format("file ends after {} of {} faces", f, n_faces));
    }
    Tokens tokens(line);
    std::string_view token;
    std::int64_t size = 0;
    tokens.next(token);
    if (!parse_number(token, size) || size < 0 || size > std::int64_t(kMaxFaceVertices)) {
      reader.fail(fmt::format("face {}: invalid vertex count '{}'", f, token));
    }
    face.clear();
    for (std::int64_t k = 0; k < size; ++k) {
      std::int64_t v = 0;
      if (!tokens.next(token) || !parse_number(token, v)) {
        reader.fail(fmt::format("face {}: expected {} vertex indices", f, size));
      }
      if (v < 0 || v >= n_vertices) {
        reader.fail(fmt::format("face {}: vertex index {} out of range [0, {})", f, v, n_vertices));
      }
      face.push_back(Index(v));
    }
    soup.add_face(face);
  }
  return soup;
}

}  // namespace reliefseg::io_detail
