#pragma once

#include <span>
#include <string>
#include <vector>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/closest_point.h"
#include "reliefseg/snake/snake_evolution.h"

namespace reliefseg {

/// One of a relief's contours: a snake on the surface and the side of it the relief lies on,
/// which is the side the snake moves into (Enclosed round a relief, Outside in one of its
/// holes, Left or Right for an open contour).
struct Contour {
  SnakeCurve curve;
  SnakeSide side = SnakeSide::Enclosed;
};

/// The curves of some contours, in their order.
std::vector<SnakeCurve> curves_of(std::span<const Contour> contours);

/// The surface the contour phases work on, with what every phase queries of it: the mesh, its
/// closest-point query, its angle-weighted vertex normals, its mean edge length and extent.
/// The edge length, the unit of every phase's steps and default radii, is that of the
/// connected components the `contours` lie on (of the whole mesh without contours), so that a
/// distant part of the scan does not change the result.
/// Holds a reference to the mesh. \throw InvalidInput if the mesh has no faces.
struct SurfaceContext {
  explicit SurfaceContext(const SurfaceMesh& mesh, std::span<const Curve> contours = {});

  const SurfaceMesh& mesh;
  ClosestPointQuery surface;
  VertexData<Vec3> normals;
  double edge;    ///< mean edge length of the contours' components
  double extent;  ///< the diagonal of the mesh's bounding box
};

/// Why an approach's own checks cannot vouch for its boundary (relief/smoothed_boundary.h,
/// relief/relief_extraction.h).
enum class FailureReason {
  Collapsed,         ///< the contours enclose no vertex
  WholeMesh,         ///< the contours enclose the whole mesh
  Unsettled,         ///< a snake phase ran out of iterations: nothing held the snake
  NoStep,            ///< too little of the contour lies on a step
  NoReliefBeside,    ///< no snaxel sees both the region and the background
  NotRaised,         ///< the region lies below the background beside it
  StepBelowTexture,  ///< the step is no higher than the texture beside it
  TooManyParts,      ///< the region has more connected parts than contours round the relief
  MissingParts,      ///< fewer parts than contours round the relief: a contour lost its relief
  ReliefLeftOut,     ///< relief the classification found lies well outside the final contours
  StepMissing,       ///< along part of the contours no relief step lies across them
  SpotsContradict,   ///< most of a training spot lies on the other class's side of the contours
  HoleOutside,       ///< a hole's contour no longer lies inside the contour round its relief
  ContourOnRelief,   ///< a contour runs over surface classified as relief
  SidesDisagree,     ///< the region's boundary runs away from the contours: their sides disagree
};

struct Failure {
  FailureReason reason;
  std::string message;  ///< what failed, with the figures
};

}  // namespace reliefseg
