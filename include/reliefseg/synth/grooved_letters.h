#pragma once

#include <cstdint>
#include <vector>

#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

struct GroovedLettersOptions {
  double groove_period = 2.0;    ///< mm
  double groove_depth = 0.4;     ///< mm
  double stroke = 10.0;          ///< width of the letters' strokes, mm (at most 12)
  std::size_t vertices = 60000;  ///< approximate vertex count
  double noise = 0.0;            ///< along the normal, standard deviation in mm
  std::uint64_t seed = 1;
};

/// Flat letters on a grooved plane, with no step between them (paper 001 Fig. 5(c)): the
/// patch of the relief scenes (100 x 70 mm) covered with parallel grooves (narrow valleys
/// across x) except on the block letters H, T and L (50 mm tall, 24-28 mm wide), which stay
/// flat at the height of the grooves' crests.
struct GroovedLetters {
  SurfaceMesh mesh;
  std::vector<int> letter;  ///< per vertex: 0 on the grooves, 1, 2, 3 on H, T, L
};

/// \throw InvalidInput if vertices < 1000, the period, depth or stroke is not positive, the
///        stroke is wider than 12 mm (the H's stems would touch), or noise < 0.
GroovedLetters make_grooved_letters(const GroovedLettersOptions& options = {});

}  // namespace reliefseg
