#include "reliefseg/synth/relief_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "iso_contours.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "shapes.h"
#include "textures.h"

namespace reliefseg {

using synth_detail::kPatchHeight;
using synth_detail::kPatchWidth;
using synth_detail::Vec2;

const std::vector<SceneSpec>& scene_catalogue() {
  static const std::vector<SceneSpec> scenes = {
      {.name = "bird-dimples",
       .description =
           "a bird on a branch (concavities, thin legs) on a plaque with regular dimples",
       .texture = TextureKind::Dimples,
       .shape = ReliefShape::Bird},
      {.name = "men-two-textures",
       .description =
           "two figures on a background of two textures: small bumps above, grooves below "
           "(the paper's 'Men')",
       .texture = TextureKind::TwoTextures,
       .shape = ReliefShape::TwoFigures},
      {.name = "lady-weak-step",
       .description =
           "a figure whose 0.8 mm step is no higher than the 1 mm stochastic pits around "
           "it (the paper's 'Lady': smoothing must fail)",
       .texture = TextureKind::Pits,
       .shape = ReliefShape::Figure,
       .step_height = 0.8,
       .wall_slope_deg = 45,
       .texture_depth = 1.0},
      {.name = "letters-knurl",
       .description = "raised letters 'RS' on a knurled pen-holder cylinder",
       .base = SceneBase::Cylinder,
       .texture = TextureKind::Knurl,
       .shape = ReliefShape::Letters,
       .step_height = 1.6,
       .texture_depth = 0.5,
       .texture_period = 3.0},
      {.name = "band-grooves",
       .description = "a wavy relief band crossing the whole plaque (two open boundaries) over "
                      "parallel grooves",
       .texture = TextureKind::Grooves,
       .shape = ReliefShape::Band,
       .wall_slope_deg = 50},
      {.name = "vase-bird",
       .description =
           "a bird with engraved detail on its top, on a vase-like surface of revolution "
           "with bumps",
       .base = SceneBase::Vase,
       .texture = TextureKind::Bumps,
       .shape = ReliefShape::Bird,
       .texture_depth = 0.5,
       .top = ReliefTop::Engraved},
      {.name = "figure-pits",
       .description = "a figure on a cylinder with stochastic pits well below its 2.4 mm step",
       .base = SceneBase::Cylinder,
       .texture = TextureKind::Pits,
       .shape = ReliefShape::Figure,
       .wall_slope_deg = 70},
  };
  return scenes;
}

const SceneSpec& find_scene(std::string_view name) {
  std::string known;
  for (const SceneSpec& spec : scene_catalogue()) {
    if (spec.name == name) return spec;
    known += (known.empty() ? "" : ", ") + spec.name;
  }
  throw InvalidInput(fmt::format("unknown scene '{}' (known: {})", name, known));
}

std::string_view to_string(SceneBase base) {
  switch (base) {
    case SceneBase::Plane:
      return "plane";
    case SceneBase::Cylinder:
      return "cylinder";
    case SceneBase::Vase:
      return "vase";
    case SceneBase::FreeForm:
      return "free-form";
  }
  return "";
}

std::string_view to_string(TextureKind texture) {
  switch (texture) {
    case TextureKind::Dimples:
      return "dimples";
    case TextureKind::Bumps:
      return "bumps";
    case TextureKind::Grooves:
      return "grooves";
    case TextureKind::Knurl:
      return "knurl";
    case TextureKind::Pits:
      return "pits";
    case TextureKind::TwoTextures:
      return "two-textures";
    case TextureKind::Scales:
      return "scales";
    case TextureKind::Noise:
      return "noise";
  }
  return "";
}

std::string_view to_string(ReliefTop top) {
  switch (top) {
    case ReliefTop::Flat:
      return "flat";
    case ReliefTop::Engraved:
      return "engraved";
    case ReliefTop::Textured:
      return "textured";
  }
  return "";
}

namespace {

/// Scene geometry as functions of the parameter point.
class SceneField {
 public:
  SceneField(const SceneSpec& spec, std::uint64_t seed)
      : spec_(spec),
        seed_(seed),
        wall_(spec.step_height / std::tan(spec.wall_slope_deg * std::numbers::pi / 180)) {}

  double distance(const Vec2& p) const {
    return spec_.outline ? spec_.outline(p) : synth_detail::shape_distance(spec_.shape, p);
  }
  double wall_width() const { return wall_; }

  /// Displacement along the base normal: texture outside, a step of height h over the wall,
  /// engraved rings or fine bumps on the top a millimetre in from the wall.
  double height(const Vec2& p) const {
    const double s = distance(p);
    const double rise = std::clamp(-s / wall_, 0.0, 1.0);
    const double step = spec_.step_height * rise * rise * (3 - 2 * rise);  // smoothstep wall
    double top = 0;
    if (spec_.top == ReliefTop::Engraved && s < -wall_ - 1.0) {
      const double ring = 0.5 + 0.5 * std::cos(2 * std::numbers::pi * s / spec_.top_period);
      top = -spec_.top_depth * std::pow(ring, 6);
    } else if (spec_.top == ReliefTop::Textured && s < -wall_) {
      top = std::min(1.0, (-s - wall_) / 1.0) *
            synth_detail::cap_grid(p, spec_.top_period, spec_.top_depth);
    }
    return (1 - rise) * synth_detail::texture_height(spec_, p, seed_) + step + top;
  }

  Vec3 surface(const Vec2& p) const {
    const synth_detail::BasePoint b = synth_detail::base_point(spec_.base, p);
    return b.position + height(p) * b.normal;
  }

 private:
  const SceneSpec& spec_;
  std::uint64_t seed_;
  double wall_;
};

std::vector<Curve> to_curves(const SceneField& field,
                             const std::vector<synth_detail::Polyline2d>& lines) {
  std::vector<Curve> curves;
  for (const auto& line : lines) {
    if (line.points.size() < 2) continue;
    Curve curve{.closed = line.closed};
    for (const Vec2& p : line.points) curve.points.push_back(field.surface(p));
    curves.push_back(std::move(curve));
  }
  return curves;
}

/// Up to `count` spot centres spread over the candidates (farthest-point order).
std::vector<Vec2> spread(const std::vector<Vec2>& candidates, std::size_t count) {
  std::vector<Vec2> chosen;
  if (candidates.empty()) return chosen;
  chosen.push_back(candidates[candidates.size() / 2]);
  while (chosen.size() < count) {
    double best = 0;
    const Vec2* pick = nullptr;
    for (const Vec2& c : candidates) {
      double nearest = 1e300;
      for (const Vec2& s : chosen) nearest = std::min(nearest, (c - s).norm());
      if (nearest > best) best = nearest, pick = &c;
    }
    if (!pick || best <= 0) break;
    chosen.push_back(*pick);
  }
  return chosen;
}

/// Up to `count` spot centres drawn at random from the candidates, `gap` apart where they fit
/// (else closer), as a user clicks.
std::vector<Vec2> scatter(std::vector<Vec2> candidates, std::size_t count, double gap,
                          std::mt19937_64& random) {
  for (std::size_t i = candidates.size(); i > 1; --i) {  // Fisher-Yates, the same everywhere
    std::swap(candidates[i - 1], candidates[random() % i]);
  }
  std::vector<Vec2> chosen;
  for (double spacing : {gap, gap / 2, gap / 4}) {
    for (const Vec2& c : candidates) {
      if (chosen.size() == count) return chosen;
      if (std::all_of(chosen.begin(), chosen.end(),
                      [&](const Vec2& s) { return (c - s).norm() >= spacing; })) {
        chosen.push_back(c);
      }
    }
  }
  return chosen;
}

/// Spots well inside each class; the radius shrinks until thin reliefs hold a spot. Random
/// spots have their centres on the relief's top, off its wall.
TrainingSpots make_spots(const SceneSpec& spec, const SceneField& field, double unit,
                         std::uint64_t seed) {
  const SceneInput& input = spec.input;
  std::mt19937_64 random(seed * 0xD1B54A32D192ED03ULL + 11);
  const auto pick = [&](const std::vector<Vec2>& candidates, std::size_t count, double radius) {
    return input.random_spots ? scatter(candidates, count, 2 * radius, random)
                              : spread(candidates, count);
  };
  // Grid points at least `margin` inside the patch that pass `keep`.
  auto candidates = [](double margin, auto&& keep) {
    std::vector<Vec2> result;
    for (double x = margin; x < kPatchWidth - margin; x += 1.0) {
      for (double y = margin; y < kPatchHeight - margin; y += 1.0) {
        if (keep(Vec2(x, y))) result.emplace_back(x, y);
      }
    }
    return result;
  };
  TrainingSpots spots;
  const double wanted = input.spot_radius_periods * spec.texture_period;
  // Relief spots fit inside the relief (wall included): thin reliefs get smaller spots.
  double deepest = 0;
  for (const Vec2& p : candidates(1.0, [](const Vec2&) { return true; })) {
    deepest = std::max(deepest, -field.distance(p));
  }
  const double radius = std::max(std::min(wanted, 0.6 * deepest), 2 * unit);
  const double off_wall = input.random_spots ? field.wall_width() + 0.3 : 0.0;
  const std::vector<Vec2> inside = candidates(radius + 1, [&](const Vec2& p) {
    return field.distance(p) < -std::max(radius + 0.3, off_wall);
  });
  for (const Vec2& c : pick(inside, input.relief_spots, radius)) {
    spots.relief.push_back({.center = field.surface(c), .radius = radius});
  }
  const auto background = [&](bool upper, double r) {
    return candidates(r + 1, [&](const Vec2& p) {
      return field.distance(p) > r + 2 && (spec.texture != TextureKind::TwoTextures ||
                                           synth_detail::in_upper_region(p) == upper);
    });
  };
  // Both background textures of a two-texture scene get spots; where a relief leaves no room
  // for spots of the wanted radius (a relief over most of the patch), they shrink until some fit.
  const bool two = spec.texture == TextureKind::TwoTextures;
  for (bool upper : two ? std::vector<bool>{true, false} : std::vector<bool>{true}) {
    const std::size_t count =
        two ? (input.background_spots + (upper ? 1 : 0)) / 2 : input.background_spots;
    double r = wanted;
    std::vector<Vec2> room = background(upper, r);
    while (room.empty() && r > 2 * unit) {
      r = std::max(0.8 * r, 2 * unit);
      room = background(upper, r);
    }
    for (const Vec2& c : pick(room, count, r)) {
      spots.background.push_back({.center = field.surface(c), .radius = r});
    }
  }
  return spots;
}

/// The user's contour along an offset outline: `count` points, more where a chord between two
/// would come within `clearance` of the relief, its first point `start` of the way round.
std::vector<Vec2> user_contour(const SceneField& field, const synth_detail::Polyline2d& line,
                               const SceneInput& input, double clearance) {
  std::size_t count = std::max<std::size_t>(input.contour_points, line.closed ? 3 : 2);
  std::vector<Vec2> points;
  const auto chords_clear = [&] {
    for (std::size_t i = 0; i + (line.closed ? 0 : 1) < points.size(); ++i) {
      const Vec2 &a = points[i], &b = points[(i + 1) % points.size()];
      for (int k = 1; k < 8; ++k) {
        if (field.distance(a + (b - a) * (k / 8.0)) < clearance) return false;
      }
    }
    return true;
  };
  for (;; count = count * 3 / 2) {
    points = synth_detail::resample(line, count);
    if (count >= 4 * line.points.size() || chords_clear()) break;
  }
  if (line.closed) {
    const auto shift = std::ptrdiff_t(std::lround(input.contour_start * double(points.size())));
    std::rotate(points.begin(), points.begin() + shift % std::ptrdiff_t(points.size()),
                points.end());
  }
  if (input.clockwise) std::reverse(points.begin(), points.end());
  return points;
}

std::vector<Curve> user_contours(const SceneField& field,
                                 const std::vector<synth_detail::Polyline2d>& lines,
                                 const SceneInput& input, double clearance) {
  std::vector<Curve> curves;
  for (const auto& line : lines) {
    if (line.points.size() < 2) continue;
    Curve curve{.closed = line.closed};
    for (const Vec2& p : user_contour(field, line, input, clearance)) {
      curve.points.push_back(field.surface(p));
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

}  // namespace

ReliefScene make_scene(const SceneSpec& spec, const SceneOptions& options) {
  if (options.vertices < 1000) {
    throw InvalidInput(
        fmt::format("a relief scene needs at least 1000 vertices, got {}", options.vertices));
  }
  if (!(options.noise >= 0)) throw InvalidInput("synth: noise must be non-negative");
  if (!(spec.step_height > 0) || !(spec.wall_slope_deg > 0 && spec.wall_slope_deg < 90) ||
      !(spec.texture_depth >= 0) || !(spec.texture_period > 0)) {
    throw InvalidInput(
        fmt::format("synth: scene '{}' needs h > 0, a wall slope in (0, 90) degrees, "
                    "texture depth >= 0 and period > 0",
                    spec.name));
  }
  const SceneField field(spec, options.seed);
  ReliefScene scene;
  scene.mesh = synth_detail::make_patch(options.vertices, options.seed);
  std::mt19937_64 random(options.seed * 0x9E3779B97F4A7C15ULL + 7);
  std::normal_distribution<double> noise(0.0, options.noise);
  scene.labels.resize(scene.mesh.n_vertices());
  for (Vertex v : scene.mesh.vertices()) {
    const Vec2 p = scene.mesh.position(v).head<2>();
    const synth_detail::BasePoint b = synth_detail::base_point(spec.base, p);
    scene.labels[v.idx()] = field.distance(p) < 0 ? 1 : 0;
    scene.mesh.position(v) =
        b.position + (field.height(p) + (options.noise > 0 ? noise(random) : 0.0)) * b.normal;
  }
  scene.mean_edge_length = mean_edge_length(scene.mesh);
  scene.relief_height = spec.step_height;
  scene.texture_radius = spec.texture_period;

  const auto distance = [&](const Vec2& p) { return field.distance(p); };
  const double cell = 0.2;
  scene.boundary =
      to_curves(field, synth_detail::iso_contours(distance, kPatchWidth, kPatchHeight, cell));
  // The user's rough contours: the outline pushed out by 3 h onto the background, and a loop
  // inside each hole of the relief (the background it encloses), h / 2 off its wall.
  const auto offset_by = [&](double offset) {
    return [&field, offset](const Vec2& p) { return field.distance(p) - offset; };
  };
  const auto goes_round_a_hole = [&](const synth_detail::Polyline2d& line, double offset) {
    return synth_detail::goes_round_a_hole(line, offset_by(offset), cell);
  };
  const double around = spec.input.contour_offset_h * spec.step_height;
  const double in_holes = 0.5 * spec.step_height;
  std::vector<synth_detail::Polyline2d> outlines =
      synth_detail::iso_contours(offset_by(around), kPatchWidth, kPatchHeight, cell);
  std::erase_if(outlines, [&](const auto& line) { return goes_round_a_hole(line, around); });
  std::vector<synth_detail::Polyline2d> holes =
      synth_detail::iso_contours(offset_by(in_holes), kPatchWidth, kPatchHeight, cell);
  // Loops in holes smaller than a texture period squared are the iso-lines' sampling, or holes
  // too small for a user to draw a contour in.
  std::erase_if(holes, [&](const auto& line) {
    return !goes_round_a_hole(line, in_holes) ||
           synth_detail::enclosed_area(line) < spec.texture_period * spec.texture_period;
  });
  scene.hole_contours = holes.size();
  outlines.insert(outlines.end(), holes.begin(), holes.end());
  scene.contours = user_contours(field, outlines, spec.input, 0.25 * spec.step_height);
  scene.spots = make_spots(spec, field, scene.mean_edge_length, options.seed);
  return scene;
}

SceneBaseTruth scene_base_truth(const SceneSpec& spec, const SceneOptions& options,
                                const ReliefScene& scene) {
  // The mesh's parameter points, as make_scene laid them out before displacing them.
  const SurfaceMesh patch = synth_detail::make_patch(options.vertices, options.seed);
  if (patch.n_vertices() != scene.mesh.n_vertices()) {
    throw std::logic_error("scene_base_truth: the scene was not made with these options");
  }
  constexpr int kSamples = 8;  // a side of the square the texture's mean is taken over
  SceneBaseTruth truth;
  truth.base.resize(patch.n_vertices());
  truth.normal.resize(patch.n_vertices());
  truth.height.resize(patch.n_vertices());
  const auto n = std::ptrdiff_t(patch.n_vertices());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vertex v{Index(i)};
    const Vec2 p = patch.position(v).head<2>();
    double mean = 0;
    for (int a = 0; a < kSamples; ++a) {
      for (int b = 0; b < kSamples; ++b) {
        const Vec2 q = p + spec.texture_period * (Vec2(a, b) / kSamples - Vec2(0.5, 0.5));
        mean += synth_detail::texture_height(spec, q, options.seed);
      }
    }
    mean /= kSamples * kSamples;
    const synth_detail::BasePoint b = synth_detail::base_point(spec.base, p);
    truth.base[v.idx()] = b.position + mean * b.normal;
    truth.normal[v.idx()] = b.normal;
    truth.height[v.idx()] = (scene.mesh.position(v) - b.position).dot(b.normal) - mean;
  }
  return truth;
}

}  // namespace reliefseg
