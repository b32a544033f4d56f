#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "reliefseg/core/mesh_builder.h"

namespace reliefseg::io_detail {

/// Merges corners at exactly the same position into one vertex, in order of first appearance.
class Welder {
 public:
  explicit Welder(PolygonSoup& soup) : soup_(soup) {}

  Index vertex(const Vec3& p) {
    ++corners_;
    std::array<std::uint64_t, 3> key;
    for (int k = 0; k < 3; ++k) {
      const double c = p[k] == 0 ? 0.0 : p[k];  // -0 and +0 are one position
      std::memcpy(&key[k], &c, sizeof(double));
    }
    const auto [it, inserted] = ids_.try_emplace(key, Index(soup_.points.size()));
    if (inserted) soup_.points.push_back(p);
    return it->second;
  }
  void finish() { soup_.welded_corners = corners_ - soup_.points.size(); }

 private:
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
      std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ULL;
      h = (h ^ (h >> 29) ^ k[1]) * 0xBF58476D1CE4E5B9ULL;
      h = (h ^ (h >> 31) ^ k[2]) * 0x94D049BB133111EBULL;
      return std::size_t(h ^ (h >> 32));
    }
  };
  PolygonSoup& soup_;
  std::unordered_map<std::array<std::uint64_t, 3>, Index, KeyHash> ids_;
  std::size_t corners_ = 0;
};

/// Merges the soup's vertices at exactly the same position (a triangle soup's corners), in
/// order of first appearance, and renumbers its faces. \pre every index is below
/// soup.points.size().
inline void weld_positions(PolygonSoup& soup) {
  PolygonSoup welded;
  Welder welder(welded);
  std::vector<Index> id(soup.points.size());
  for (std::size_t v = 0; v < soup.points.size(); ++v) id[v] = welder.vertex(soup.points[v]);
  welder.finish();
  for (Index& i : soup.indices) i = id[i];
  soup.points = std::move(welded.points);
  soup.welded_corners += welded.welded_corners;
}

}  // namespace reliefseg::io_detail
