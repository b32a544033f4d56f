#include "reliefseg/synth/random_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "iso_contours.h"
#include "reliefseg/core/errors.h"
#include "shapes.h"

namespace reliefseg {

using synth_detail::kPatchHeight;
using synth_detail::kPatchWidth;
using synth_detail::Vec2;

namespace {

/// Uniform draws that are the same with every standard library (std's distributions are not).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed * 0x9E3779B97F4A7C15ULL + 0x5EED) {}
  double uniform(double a, double b) { return a + (b - a) * double(engine_() >> 11) * 0x1.0p-53; }
  /// a to b; the factor keeps the product below b - a + 1 whatever the rounding.
  int integer(int a, int b) { return a + int(uniform(0, 1) * (b - a + 1) * 0.999999999); }
  bool chance(double p) { return uniform(0, 1) < p; }
  double angle() { return uniform(0, 2 * std::numbers::pi); }

 private:
  std::mt19937_64 engine_;
};

Vec2 direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

/// A star-shaped body: radius R (1 + sum_k a_k cos(k theta + phi_k)) about its centre.
struct Blob {
  Vec2 centre;
  double radius = 0;
  std::array<double, 5> amplitude{}, phase{};  // harmonics k = 2..6

  double outline_radius(double theta) const {
    double r = 1;
    for (int k = 0; k < 5; ++k) r += amplitude[k] * std::cos((k + 2) * theta + phase[k]);
    return radius * r;
  }
  /// (rho - r(theta)) over its gradient's norm: the distance to first order near the outline.
  double distance(const Vec2& p) const {
    const Vec2 q = p - centre;
    const double rho = q.norm(), theta = std::atan2(q.y(), q.x());
    double derivative = 0;
    for (int k = 0; k < 5; ++k) {
      derivative -= radius * amplitude[k] * (k + 2) * std::sin((k + 2) * theta + phase[k]);
    }
    const double slope = derivative / std::max(rho, 1e-9);
    return (rho - outline_radius(theta)) / std::sqrt(1 + slope * slope);
  }
};

/// A stroke of half-width w along a polyline.
struct Stroke {
  std::vector<Vec2> points;
  double half_width = 0;

  double distance(const Vec2& p) const {
    double d = 1e300;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Vec2 a = points[i], ab = points[i + 1] - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (p - (a + t * ab)).norm());
    }
    return d - half_width;
  }
};

/// A wavy band crossing the patch from left to right: centre line
/// y = y0 + slope x + A sin(2 pi x / wavelength + phase).
struct Band {
  double y0 = 35, slope = 0, amplitude = 0, wavelength = 100, phase = 0, half_width = 5;

  double distance(const Vec2& p) const {
    const double w = 2 * std::numbers::pi / wavelength;
    const double centre = y0 + slope * p.x() + amplitude * std::sin(w * p.x() + phase);
    const double tangent = slope + amplitude * w * std::cos(w * p.x() + phase);
    return std::abs(p.y() - centre) / std::sqrt(1 + tangent * tangent) - half_width;
  }
};

/// The union of blobs, limbs and bands, less notches and holes.
struct Outline {
  std::vector<Blob> blobs;
  std::vector<Stroke> limbs, notches;
  std::vector<Blob> holes;
  std::vector<Band> bands;

  double distance(const Vec2& p) const {
    double inside = 1e300, cut = 1e300;
    for (const Blob& b : blobs) inside = std::min(inside, b.distance(p));
    for (const Stroke& s : limbs) inside = std::min(inside, s.distance(p));
    for (const Band& b : bands) inside = std::min(inside, b.distance(p));
    for (const Stroke& s : notches) cut = std::min(cut, s.distance(p));
    for (const Blob& h : holes) cut = std::min(cut, h.distance(p));
    return std::max(inside, -cut);
  }
};

struct SceneLook {
  double h = 0, period = 0, wall = 0;
};

Blob draw_blob(Draw& draw, double radius, bool star) {
  Blob blob{.radius = radius};
  for (int k = 0; k < 5; ++k) {
    blob.amplitude[k] = draw.uniform(0, 0.1) / std::sqrt(k + 1.0);
    blob.phase[k] = draw.angle();
  }
  if (star) blob.amplitude[draw.integer(2, 4)] = draw.uniform(0.15, 0.3);
  return blob;
}

/// One relief about `centre`: a body, 0-3 limbs 1-4 periods wide, 0-2 notches with mouths 1-3
/// periods wide, and sometimes a hole. Widths are at least 2.5 mm (3 edges at 14k vertices).
std::string draw_relief(Draw& draw, const SceneLook& look, Vec2 centre, double radius,
                        Outline& outline) {
  const bool star = draw.chance(0.35);
  Blob body = draw_blob(draw, radius, star);
  body.centre = centre;
  const int limbs = draw.integer(0, 3), notches = draw.integer(0, 2);
  for (int i = 0; i < limbs; ++i) {
    const double theta = draw.angle(), length = draw.uniform(0.8, 1.6) * radius;
    const Vec2 start = centre + 0.5 * body.outline_radius(theta) * direction(theta);
    const Vec2 bend = start + 0.5 * length * direction(theta);
    const Vec2 end = bend + 0.5 * length * direction(theta + draw.uniform(-0.9, 0.9));
    const double half = std::clamp(draw.uniform(0.5, 2) * look.period, 1.25, 0.4 * radius);
    outline.limbs.push_back({.points = {start, bend, end}, .half_width = half});
  }
  for (int i = 0; i < notches; ++i) {
    const double theta = draw.angle(), r = body.outline_radius(theta);
    const double half = std::clamp(draw.uniform(0.5, 1.5) * look.period, 1.25, 0.25 * radius);
    outline.notches.push_back({.points = {centre + (r + 2 * half + 2) * direction(theta),
                                          centre + draw.uniform(0.3, 0.6) * r * direction(theta)},
                               .half_width = half});
  }
  const double smallest = look.wall + 1.5 * look.h, largest = 0.4 * radius;
  const bool hole = draw.chance(0.35) && smallest < largest;
  if (hole) {
    Blob h =
        draw_blob(draw, std::clamp(draw.uniform(1.5, 3) * look.period, smallest, largest), false);
    h.centre = centre + draw.uniform(0, 0.25) * radius * direction(draw.angle());
    outline.holes.push_back(h);
  }
  outline.blobs.push_back(body);
  return fmt::format("{} of radius {:.1f} with {} limb(s), {} notch(es){}", star ? "star" : "blob",
                     radius, limbs, notches, hole ? " and a hole" : "");
}

struct GridSummary {
  int components = 0;              ///< of the relief
  double share = 0;                ///< of the patch that is relief
  double deepest = 0;              ///< the largest distance inside the relief
  double smallest_pocket = 1e300;  ///< area of the smallest background piece the relief encloses
};

/// The outline on a grid of 0.5 mm cells: 4-connected pieces of either side, the relief's
/// share and depth.
GridSummary summarise(const Outline& outline) {
  constexpr double cell = 0.5;
  const int nx = int(kPatchWidth / cell), ny = int(kPatchHeight / cell);
  std::vector<char> relief(std::size_t(nx * ny));
  GridSummary summary;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double d = outline.distance({(i + 0.5) * cell, (j + 0.5) * cell});
      relief[std::size_t(j * nx + i)] = d < 0;
      summary.share += d < 0;
      summary.deepest = std::max(summary.deepest, -d);
    }
  }
  summary.share /= double(nx * ny);
  std::vector<char> seen(relief.size(), 0);
  std::vector<int> stack;
  for (int start = 0; start < nx * ny; ++start) {
    if (seen[std::size_t(start)]) continue;
    const char side = relief[std::size_t(start)];
    std::size_t cells = 0;
    bool on_border = false;
    stack.assign(1, start);
    seen[std::size_t(start)] = 1;
    while (!stack.empty()) {
      const int c = stack.back(), i = c % nx, j = c / nx;
      stack.pop_back();
      ++cells;
      on_border = on_border || i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
      for (const auto& [a, b] : {std::pair{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}}) {
        const auto n = std::size_t(b * nx + a);
        if (a < 0 || b < 0 || a >= nx || b >= ny || seen[n] || relief[n] != side) continue;
        seen[n] = 1;
        stack.push_back(b * nx + a);
      }
    }
    if (side) ++summary.components;
    if (!side && !on_border) {
      summary.smallest_pocket = std::min(summary.smallest_pocket, double(cells) * cell * cell);
    }
  }
  return summary;
}

/// Whether the contours `offset` out from the outline fit the patch as a user draws them (one
/// closed loop round each relief, or for a band one open curve each side from the left border
/// to the right), and the loops h / 2 into its holes each enclose at least `hole_area`.
bool contours_fit(const Outline& outline, double offset, double h, std::size_t reliefs,
                  double hole_area) {
  const std::function<double(const Vec2&)> f = [&](const Vec2& p) {
    return outline.distance(p) - offset;
  };
  std::size_t loops = 0, lines = 0;
  for (const auto& line : synth_detail::iso_contours(f, kPatchWidth, kPatchHeight, 0.5)) {
    if (line.closed) {
      loops += !synth_detail::goes_round_a_hole(line, f, 0.5);
      continue;
    }
    const double x0 = line.points.front().x(), x1 = line.points.back().x();
    if (std::min(x0, x1) > 1 || std::max(x0, x1) < kPatchWidth - 1) return false;
    ++lines;
  }
  if (reliefs == 0 ? loops != 0 || lines != 2 : lines != 0 || loops != reliefs) return false;
  const std::function<double(const Vec2&)> g = [&](const Vec2& p) {
    return outline.distance(p) - 0.5 * h;
  };
  for (const auto& line : synth_detail::iso_contours(g, kPatchWidth, kPatchHeight, 0.5)) {
    if (synth_detail::goes_round_a_hole(line, g, 0.5) &&
        synth_detail::enclosed_area(line) < hole_area) {
      return false;
    }
  }
  return true;
}

/// Centres for `count` reliefs of the given radius, 2 (radius + gap) apart and inside the patch.
std::vector<Vec2> place(Draw& draw, std::size_t count, double radius, double gap) {
  std::vector<Vec2> centres;
  const double margin = radius + gap;
  for (int attempt = 0; attempt < 200 && centres.size() < count; ++attempt) {
    const Vec2 c(draw.uniform(margin, kPatchWidth - margin),
                 draw.uniform(margin, kPatchHeight - margin));
    if (std::all_of(centres.begin(), centres.end(),
                    [&](const Vec2& o) { return (c - o).norm() > 2 * margin; })) {
      centres.push_back(c);
    }
  }
  return centres;
}

constexpr std::array kTextures = {
    TextureKind::Dimples, TextureKind::Bumps,  TextureKind::Grooves, TextureKind::Knurl,
    TextureKind::Pits,    TextureKind::Scales, TextureKind::Noise,   TextureKind::TwoTextures};
constexpr std::array kBases = {SceneBase::Plane, SceneBase::Cylinder, SceneBase::Vase,
                               SceneBase::FreeForm};

/// Everything of the spec but the outline and the contours' offset.
SceneSpec draw_spec(Draw& draw) {
  SceneSpec spec;
  spec.step_height = draw.uniform(1.5, 3.0);
  const double h = spec.step_height;
  spec.texture_period = std::clamp(draw.uniform(0.5, 3) * h, 2.0, 7.0);
  spec.texture_depth = draw.uniform(0.1, 1.0) * h;
  spec.texture = kTextures[std::size_t(draw.integer(0, int(kTextures.size()) - 1))];
  spec.texture_angle_deg = draw.uniform(0, 180);
  spec.base = kBases[std::size_t(draw.integer(0, int(kBases.size()) - 1))];
  spec.wall_slope_deg = draw.uniform(30, 85);
  const double top = draw.uniform(0, 1);
  spec.top = top < 0.5 ? ReliefTop::Flat : top < 0.75 ? ReliefTop::Engraved : ReliefTop::Textured;
  spec.top_period = draw.uniform(1.2, 2.5);
  spec.top_depth = draw.uniform(0.05, 0.15) * h;
  spec.input = {.relief_spots = std::size_t(draw.integer(2, 5)),
                .background_spots = std::size_t(draw.integer(2, 5)),
                .spot_radius_periods = draw.uniform(0.4, 2),
                .contour_offset_h = draw.uniform(1, 8),
                .contour_points = std::size_t(draw.integer(8, 64)),
                .contour_start = draw.uniform(0, 1),
                .clockwise = draw.chance(0.5),
                .random_spots = true};
  return spec;
}

}  // namespace

RandomScene make_random_scene(const RandomSceneOptions& options) {
  if (options.vertices != 0 && options.vertices < 1000) {
    throw InvalidInput(
        fmt::format("a relief scene needs at least 1000 vertices, got {}", options.vertices));
  }
  Draw draw(options.seed);
  RandomScene result;
  result.spec = draw_spec(draw);
  SceneSpec& spec = result.spec;
  const SceneLook look{
      .h = spec.step_height,
      .period = spec.texture_period,
      .wall = spec.step_height / std::tan(spec.wall_slope_deg * std::numbers::pi / 180)};
  const bool band = draw.chance(0.15);
  const double reliefs_draw = draw.uniform(0, 1);
  result.reliefs = band ? 0 : reliefs_draw < 0.55 ? 1 : reliefs_draw < 0.85 ? 2 : 3;
  const double noise = draw.uniform(0, 0.04);
  const double vertices = std::exp(draw.uniform(std::log(1e4), std::log(1.2e5)));
  auto outline = std::make_shared<Outline>();
  for (int attempt = 0;; ++attempt) {
    if (attempt == 1000) throw SolverError("synth random: no valid scene in 1000 draws");
    // Later attempts draw smaller reliefs and nearer contours, so that every seed gives a scene.
    const double shrink = std::max(std::pow(0.97, attempt), 0.6);
    *outline = {};
    std::string words;
    if (band) {
      const Band b{.y0 = draw.uniform(28, 42),
                   .slope = draw.uniform(-0.12, 0.12),
                   .amplitude = draw.uniform(0, 8),
                   .wavelength = draw.uniform(50, 150),
                   .phase = draw.angle(),
                   .half_width = std::clamp(draw.uniform(1, 3) * look.period, 3.0, 12.0) * shrink};
      outline->bands.push_back(b);
      words = fmt::format("a band {:.1f} mm wide crossing the patch", 2 * b.half_width);
    } else {
      const double ranges[3][2] = {{12, 20}, {8, 13}, {6, 10}};
      const auto& range = ranges[result.reliefs - 1];
      const double radius = draw.uniform(range[0], range[1]) * shrink;
      const std::vector<Vec2> centres = place(draw, result.reliefs, 1.3 * radius, look.h + 2);
      if (centres.size() < result.reliefs) continue;
      for (const Vec2& c : centres) {
        words += (words.empty() ? "" : "; ") + draw_relief(draw, look, c, radius, *outline);
      }
    }
    // One piece per relief (a notch may cut a limb off), a top to click spots on (2 edges wide
    // at 10k vertices), and no
    // background pocket enclosed by limbs too small for a user to draw a contour in.
    const double pocket = std::max(20.0, 3 * look.period * look.period);
    const GridSummary grid = summarise(*outline);
    if (grid.components != int(std::max<std::size_t>(result.reliefs, 1)) || grid.share < 0.03 ||
        grid.share > 0.45 || grid.deepest < std::max(look.wall + 2, 3.5) ||
        grid.smallest_pocket < pocket) {
      continue;
    }
    const auto fit = [&](double offset) {
      return contours_fit(*outline, offset, look.h, result.reliefs, 0.3 * pocket);
    };
    double offset = std::max(spec.input.contour_offset_h * look.h * shrink, look.h);
    while (offset > look.h && !fit(offset)) offset = std::max(0.8 * offset, look.h);
    if (!fit(offset)) continue;
    spec.input.contour_offset_h = offset / look.h;
    result.outline = words;
    break;
  }
  spec.name = fmt::format("random-{}", options.seed);
  spec.description = result.outline;
  spec.outline = [outline](const Vec2& p) { return outline->distance(p); };
  result.options = {
      .vertices = options.vertices ? options.vertices : std::size_t(std::lround(vertices)),
      .seed = options.seed,
      .noise = noise};
  result.scene = make_scene(spec, result.options);
  return result;
}

}  // namespace reliefseg
