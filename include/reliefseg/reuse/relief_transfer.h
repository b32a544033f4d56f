#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "reliefseg/core/surface_mesh.h"
#include "reliefseg/reuse/conformal_flattening.h"
#include "reliefseg/reuse/height_map.h"

namespace reliefseg {

struct ReliefTransferOptions {
  Vec3 at = Vec3::Zero();  ///< where the relief's centre goes: the target's point nearest it
  /// If given, the relief's centre goes where the ray from `at` along it first meets the target
  /// (a view direction), and the relief faces back along it.
  std::optional<Vec3> direction;
  double rotate = 0;        ///< degrees, counterclockwise about the target's normal
  double scale = 1;         ///< the map's lengths on the target, times this
  double height_scale = 1;  ///< the heights times this (negative engraves the relief)
  /// Model units: outside the relief's outline its foot's heights fade to 0 over this width;
  /// 0 takes 4 pixels of the map (times `scale`).
  double blend = 0;
  /// Degrees: a target edge under the footprint whose faces meet at more than this is a sharp
  /// feature the relief would fold over.
  double sharp_angle = 40;
};

/// A target surface carrying a relief.
struct ReliefTransfer {
  SurfaceMesh mesh;  ///< the target, refined under the footprint and displaced
  std::vector<std::uint8_t>
      labels;                  ///< per vertex, 1 where the relief or its foot's blend moved it
  std::vector<double> height;  ///< per vertex, how far it moved along the target's normal
  /// per vertex, the map point (pixel coordinates, pixel (i, j)'s centre at (i + 0.5, j + 0.5))
  /// whose height displaced it; NaN beyond the footprint
  std::vector<Eigen::Vector2d> map_point;
  Vec3 anchor = Vec3::Zero();       ///< the relief's centre on the target
  Vec3 normal = Vec3::Zero();       ///< the target's outward normal there
  std::size_t added_vertices = 0;   ///< by the refinement
  FlatteningDistortion distortion;  ///< of the target's patch laid flat under the relief
  double seconds = 0;
};

/// Places a height map's relief on another surface (paper 000 §1's purpose: re-applying a
/// scanned relief to a new design). The target's patch around the anchor (its faces within 1.5
/// footprint radii along the edges) is laid flat by a least squares conformal map, turned so that
/// the map's x axis lies along the model's x axis projected on the tangent plane (y where the
/// normal is near x: the height map's own view, so that a round trip keeps the orientation),
/// and scaled to be isometric around the anchor; the map's centre (its relief pixels' mean)
/// goes to the anchor. The target's edges under the footprint are split at their midpoints,
/// longest first, until none is longer than 4/3 of the map's pixel (times `scale`): the
/// surface keeps its shape, the flat chart its linear map. Each vertex there then moves along
/// the target's normal (its corners' normals interpolated) by the map's height at its chart
/// point, bilinearly, times `height_scale`; beyond the relief's outline the nearest relief
/// pixel's height fades smoothly to 0 over `blend`. The target's vertices, faces and orientation
/// are kept elsewhere, so the result is closed wherever the target was. The outward side is the
/// faces' normals' (turned for a closed target whose faces face inwards; against `direction`
/// when given).
/// \throw InvalidInput if the map has no relief pixel or the options are not finite (scale
///        positive), if `at` lies farther than 5% of the target's size from it or the ray misses
///        it, if the footprint runs off the target's border, wraps around it, covers a hole or
///        crosses an edge sharper than `sharp_angle`, or if the displaced relief would turn
///        triangles over (heights beyond the target's curvature radius).
ReliefTransfer transfer_relief(const SurfaceMesh& target, const HeightMap& map,
                               const ReliefTransferOptions& options = {});

}  // namespace reliefseg
