#pragma once

#include <cstdint>
#include <string>

#include "reliefseg/synth/relief_scene.h"

namespace reliefseg {

struct RandomSceneOptions {
  std::uint64_t seed = 1;
  std::size_t vertices = 0;  ///< 0 = drawn, log-uniform in 10k-120k
};

/// A scene of the random family and what was drawn for it (docs/accuracy.md lists the
/// distribution).
struct RandomScene {
  SceneSpec spec;           ///< base, texture, h, wall, top, the outline and the user's input
  SceneOptions options;     ///< vertices and scanner noise
  std::string outline;      ///< what the outline is made of, in words
  std::size_t reliefs = 0;  ///< separate reliefs; 0 for a band crossing the patch
  ReliefScene scene;
};

/// Draws a scene from the random family: blobby or star-shaped reliefs (1-3) with thin limbs,
/// narrow notches and holes, or a band crossing the patch; a texture of any kind, period 0.5-3 h
/// and depth 0.1-1 h; any base; walls 30-85 degrees; flat, engraved or textured tops; 2-5 spots a
/// class of radius 0.4-2 periods; rough contours 1-8 h out with 8-64 points starting anywhere.
/// Everything but the mesh's sampling is drawn from the seed alone, so one seed at two vertex
/// counts is one scene at two resolutions (but for relief spots, at least 2 mean edge lengths
/// in radius).
/// \throw InvalidInput if vertices is given and below 1000.
RandomScene make_random_scene(const RandomSceneOptions& options);

}  // namespace reliefseg
