#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// A user-marked training spot: every vertex within geodesic distance `radius` of its centre.
struct Spot {
  std::optional<Index> vertex;  ///< the centre as a vertex id, when the file gives one
  Vec3 center = Vec3::Zero();   ///< otherwise a 3D point, snapped to the nearest surface point
  double radius = 0;            ///< geodesic radius, model units
};

/// Training spots per class (paper 000 §4.2): the `spots.json` format of docs/formats.md.
struct TrainingSpots {
  std::vector<Spot> relief;
  std::vector<Spot> background;
};

/// A polyline on or near the surface: an initial contour, a true or predicted boundary (the
/// `contour.json` format of docs/formats.md).
struct Curve {
  bool closed = true;
  std::vector<Vec3> points;
};

/// \throw InvalidInput naming the file and the item at fault (malformed JSON, missing or
///        non-numeric fields, a non-positive radius).
TrainingSpots read_spots(const std::filesystem::path& path);
std::vector<Curve> read_curves(const std::filesystem::path& path);
/// The same from a file's text, `name` standing for the file in messages.
TrainingSpots parse_spots(std::string_view text, std::string_view name);
std::vector<Curve> parse_curves(std::string_view text, std::string_view name);
/// Written atomically. \throw IoError.
void write_spots(const std::filesystem::path& path, const TrainingSpots& spots);
void write_curves(const std::filesystem::path& path, const std::vector<Curve>& curves);
/// The text write_curves writes.
std::string format_curves(const std::vector<Curve>& curves);

/// Points farther from the mesh than this many mean edge lengths are refused.
inline constexpr double kMaxSnapDistance = 5.0;

/// The vertices of every spot, per class (a vertex in spots of both classes stays in both).
struct SpotVertices {
  std::vector<Vertex> relief;
  std::vector<Vertex> background;
};

/// Resolves spots on a mesh: each centre is snapped to the nearest surface point and grown by
/// Dijkstra (core/dijkstra.h) to its radius.
/// \throw InvalidInput for an empty class, a centre farther than kMaxSnapDistance mean edge
///        lengths from the mesh, a vertex id out of range, or a spot that covers no vertex; the
///        message names the spot ("relief spot 2").
SpotVertices resolve_spots(const SurfaceMesh& mesh, const TrainingSpots& spots);
/// The same through a closest-point query of the mesh (one kept for other queries).
SpotVertices resolve_spots(const ClosestPointQuery& surface, const TrainingSpots& spots);

/// Checks curves against a mesh: enough distinct points (3 closed, 2 open), every point within
/// kMaxSnapDistance mean edge lengths of the surface (of the query's mesh, through the query),
/// and an open curve's ends within as many of the mesh's border (a mesh without one takes
/// closed curves only). \throw InvalidInput naming the curve.
void check_curves(const ClosestPointQuery& surface, const std::vector<Curve>& curves);

}  // namespace reliefseg
