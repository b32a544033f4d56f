#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// The surface the relief sits on.
enum class SceneBase { Plane, Cylinder, Vase };
/// The background's geometric texture.
enum class TextureKind { Dimples, Bumps, Grooves, Knurl, Pits, TwoTextures };
/// The relief's outline.
enum class ReliefShape { Bird, Figure, TwoFigures, Letters, Band };

/// One scene of the catalogue. Lengths in millimetres on a 100 x 70 mm patch.
struct SceneSpec {
  std::string name;
  std::string description;
  SceneBase base = SceneBase::Plane;
  TextureKind texture = TextureKind::Dimples;
  ReliefShape shape = ReliefShape::Bird;
  double step_height = 2.4;     ///< relief height h above the background (paper 000 §5: 2.4 mm)
  double wall_slope_deg = 60;   ///< steepness of the relief's wall; 90 = vertical
  double texture_depth = 0.6;   ///< depth (or height) of the texture elements
  double texture_period = 4.0;  ///< spacing of the texture elements
  bool top_detail = false;      ///< shallow engraved detail on the relief's top
};

/// The scenes `reliefseg synth` knows, in `--list` order.
const std::vector<SceneSpec>& scene_catalogue();
/// \throw InvalidInput naming the known scenes if `name` is not one.
const SceneSpec& find_scene(std::string_view name);

struct SceneOptions {
  std::size_t vertices = 60000;  ///< approximate vertex count of the patch
  std::uint64_t seed = 1;        ///< jitter, noise, random pits and diagonals
  double noise = 0.02;           ///< scanner noise along the normal, standard deviation in mm
};

/// A scanned-looking patch with its ground truth and the input a user would give.
struct ReliefScene {
  SurfaceMesh mesh;
  std::vector<std::uint8_t> labels;  ///< per vertex: 1 = relief, 0 = background
  std::vector<Curve> boundary;       ///< the true relief boundary (the wall's foot), on the surface
  TrainingSpots spots;               ///< spots well inside each class
  std::vector<Curve> contours;       ///< rough initial contours on the background: around the
                                     ///< relief, then one inside each of its holes
  std::size_t hole_contours = 0;     ///< how many of the contours (the last) lie in holes
  double mean_edge_length = 0;
  double relief_height = 0;   ///< h
  double texture_radius = 0;  ///< suggested r for the texture features: one period
};

/// Generates a scene (height field over a jittered grid on the base, displaced along the base
/// normal by texture + relief step, plus noise).
/// \throw InvalidInput if vertices < 1000, noise < 0, or the spec's h, wall slope (0-90 degrees
///        exclusive), texture depth or period are out of range.
ReliefScene make_scene(const SceneSpec& spec, const SceneOptions& options = {});

std::string_view to_string(SceneBase base);
std::string_view to_string(TextureKind texture);

}  // namespace reliefseg
