#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "reliefseg/core/annotations.h"
#include "reliefseg/core/surface_mesh.h"

namespace reliefseg {

/// The surface the relief sits on: a free-form patch is a gently curved height field
/// (curvature radius above 50 mm).
enum class SceneBase { Plane, Cylinder, Vase, FreeForm };
/// The background's geometric texture. Scales: rows of overlapping domes with a step at each
/// rim; noise: smooth value noise of the given period.
enum class TextureKind { Dimples, Bumps, Grooves, Knurl, Pits, TwoTextures, Scales, Noise };
/// The relief's outline.
enum class ReliefShape { Bird, Figure, TwoFigures, Letters, Band };
/// The relief's top: flat, engraved with rings, or carrying a fine bump texture of its own.
enum class ReliefTop { Flat, Engraved, Textured };

/// What the user gives: training spots and rough contours. Defaults are the catalogue's.
struct SceneInput {
  std::size_t relief_spots = 3;
  std::size_t background_spots = 4;  ///< a two-texture scene: half of them on each texture
  double spot_radius_periods = 1.5;  ///< in texture periods; relief spots shrink to fit the relief
  double contour_offset_h = 3;       ///< how far out the contours run around the relief, in h
  std::size_t contour_points = 32;   ///< points of each contour (more where chords would cut in)
  double contour_start = 0;          ///< where along each closed contour its first point lies, 0-1
  bool clockwise = false;            ///< contours drawn the other way round
  bool random_spots = false;         ///< spots anywhere in their class (else spread out)
};

/// One scene of the catalogue. Lengths in millimetres on a 100 x 70 mm patch.
struct SceneSpec {
  std::string name;
  std::string description;
  SceneBase base = SceneBase::Plane;
  TextureKind texture = TextureKind::Dimples;
  ReliefShape shape = ReliefShape::Bird;
  double step_height = 2.4;      ///< relief height h above the background (paper 000 §5: 2.4 mm)
  double wall_slope_deg = 60;    ///< steepness of the relief's wall; 90 = vertical
  double texture_depth = 0.6;    ///< depth (or height) of the texture elements
  double texture_period = 4.0;   ///< spacing of the texture elements
  double texture_angle_deg = 0;  ///< rotation of the texture pattern in the parameter plane
  ReliefTop top = ReliefTop::Flat;
  double top_period = 1.6;  ///< period of the top's rings or bumps
  double top_depth = 0.25;  ///< depth of the top's rings, height of its bumps
  /// When set, the relief outline in place of `shape`: the signed distance (negative inside, of
  /// unit gradient near the outline) at a point of the 100 x 70 mm parameter patch.
  std::function<double(const Eigen::Vector2d&)> outline;
  SceneInput input;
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

/// What the scene's relief sits on, per vertex of its mesh: the base without the texture (the
/// base surface displaced along its normal by the texture's local mean level, the mean of the
/// texture over a square one period wide: the level a smoothing of the background finds), its
/// normal, and each vertex's height above it along that normal (scanner noise included).
struct SceneBaseTruth {
  std::vector<Vec3> base;
  std::vector<Vec3> normal;
  std::vector<double> height;
};

/// The truth under `scene`, made by make_scene(spec, options).
/// \throw std::logic_error if the scene has another vertex count than those options make.
SceneBaseTruth scene_base_truth(const SceneSpec& spec, const SceneOptions& options,
                                const ReliefScene& scene);

std::string_view to_string(SceneBase base);
std::string_view to_string(TextureKind texture);
std::string_view to_string(ReliefTop top);

}  // namespace reliefseg
