#pragma once

#include <string_view>

#include "reliefseg/core/mesh_builder.h"

namespace reliefseg::io_detail {

PolygonSoup parse_off(std::string_view data, std::string_view name);
PolygonSoup parse_obj(std::string_view data, std::string_view name);
PolygonSoup parse_ply(std::string_view data, std::string_view name);
PolygonSoup parse_stl(std::string_view data, std::string_view name);

/// Largest vertex count of a face any reader accepts (polygons beyond it are refused).
inline constexpr std::size_t kMaxFaceVertices = 1 << 16;

}  // namespace reliefseg::io_detail
