#include "reliefseg/synth/texture_bands.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "reliefseg/core/errors.h"
#include "shapes.h"
#include "textures.h"

namespace reliefseg {

TextureBands make_texture_bands(const TextureBandsOptions& options) {
  using synth_detail::kPatchHeight;
  if (options.vertices < 1000) throw InvalidInput("texture bands: at least 1000 vertices");
  if (!(options.texture_depth >= 0) || !(options.texture_period > 0) || !(options.noise >= 0)) {
    throw InvalidInput("texture bands: depth and noise must be >= 0, the period > 0");
  }
  TextureBands bands;
  bands.mesh = synth_detail::make_patch(options.vertices, options.seed);
  std::mt19937_64 random(options.seed);
  std::normal_distribution<double> noise(0.0, options.noise);
  bands.band.resize(bands.mesh.n_vertices());
  for (const Vertex v : bands.mesh.vertices()) {
    const synth_detail::Vec2 p = bands.mesh.position(v).head<2>();
    const int band = std::clamp(int(3 * p.y() / kPatchHeight), 0, 2);
    SceneSpec spec;
    spec.texture = options.textures[band];
    spec.texture_depth = options.texture_depth;
    spec.texture_period = options.texture_period;
    const synth_detail::BasePoint b = synth_detail::base_point(options.base, p);
    const double height = synth_detail::texture_height(spec, p, options.seed) +
                          (options.noise > 0 ? noise(random) : 0.0);
    bands.band[v.idx()] = band;
    bands.mesh.position(v) = b.position + height * b.normal;
  }
  return bands;
}

}  // namespace reliefseg
