#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "reliefseg/core/surface_mesh.h"
#include "reliefseg/reuse/conformal_flattening.h"

namespace reliefseg {

struct HeightMapOptions {
  double pixel = 0;  ///< model units a pixel; 0 takes the base's mean edge length
};

/// A relief's heights over its base as an image: the base flattened, the heights rasterised.
struct HeightMap {
  int width = 0, height = 0;  ///< pixels
  double pixel = 0;           ///< model units a pixel
  std::vector<float> values;  ///< row-major, the first row at the chart's top (largest y); NaN
                              ///< outside the relief
  std::vector<Eigen::Vector2d> chart;  ///< per base vertex, its flattened position
  std::size_t charts = 0;              ///< connected pieces
  FlatteningDistortion distortion;
  double seconds = 0;
};

/// Flattens `base` (the surface under a relief, relief_base.h's BaseUnder::base) by least
/// squares conformal maps (Lévy, Petitjean, Ray & Maillot 2002: the Cauchy-Riemann residual of
/// each triangle's linear map, weighted by its area, minimised with two vertices of each
/// connected piece pinned at their 3D distance apart; one sparse Cholesky solve per piece),
/// each chart scaled to its piece's 3D area and turned and moved onto its piece seen along the
/// faces' mean normal (Kabsch's rotation: the map keeps the scan's orientation and layout;
/// charts that would overlap go side by side along x), then samples `heights` (one per base
/// vertex) at every pixel centre inside a chart triangle, linearly.
/// \throw InvalidInput if heights are not one per vertex and finite, the base has no face, or
///        the pixel is not positive or makes an image over 16384 pixels a side.
HeightMap make_height_map(const SurfaceMesh& base, std::span<const double> heights,
                          const HeightMapOptions& options = {});

/// The map's height at a point in pixel coordinates (pixel (i, j)'s centre at (i + 0.5, j + 0.5),
/// j counted down from the top row): bilinear between the four nearest pixel centres, over those
/// inside the relief where some are not; NaN where none is.
double height_at(const HeightMap& map, const Eigen::Vector2d& point);

}  // namespace reliefseg
