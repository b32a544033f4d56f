#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {

struct TextureBandsOptions {
  SceneBase base = SceneBase::Cylinder;
  /// One texture per band, bottom to top along the patch's height.
  std::array<TextureKind, 3> textures = {TextureKind::Bumps, TextureKind::Grooves,
                                         TextureKind::Knurl};
  double texture_depth = 0.8;    ///< mm
  double texture_period = 8.0;   ///< mm
  std::size_t vertices = 40000;  ///< approximate vertex count
  double noise = 0.0;            ///< along the normal, standard deviation in mm
  std::uint64_t seed = 1;
};

/// Three bands of different geometric texture on one base surface, with no step between them
/// (paper 001 Fig. 5(b)): the patch of the relief scenes (100 x 70 mm) cut into three bands of
/// equal height, each displaced by its own texture.
struct TextureBands {
  SurfaceMesh mesh;
  std::vector<int> band;  ///< per vertex, 0 .. 2
};

/// \throw InvalidInput if vertices < 1000, depth or noise < 0, or period <= 0.
TextureBands make_texture_bands(const TextureBandsOptions& options = {});

}  // namespace reliefseg
