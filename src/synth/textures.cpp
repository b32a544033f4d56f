#include "textures.h"

#include <cmath>
#include <numbers>

namespace reliefseg::synth_detail {

namespace {

/// A paraboloid cap of radius a and height `depth` at distance r from its centre.
double cap(double r, double a, double depth) {
  return r < a ? depth * (1 - (r / a) * (r / a)) : 0.0;
}

/// Parallel grooves across u: narrow valleys of the given depth.
double grooves(const Vec2& p, double period, double depth) {
  const double g = 0.5 + 0.5 * std::cos(2 * std::numbers::pi * p.x() / period);
  return -depth * std::pow(g, 4);
}

/// Knurl: two crossing families of V-grooves at 45 degrees, leaving square pyramids.
double knurl(const Vec2& p, double period, double depth) {
  auto tri = [period](double x) { return std::abs(x / period - std::floor(x / period) - 0.5) * 2; };
  const double a = (p.x() + p.y()) / std::sqrt(2.0), b = (p.x() - p.y()) / std::sqrt(2.0);
  return depth * (0.5 * (tri(a) + tri(b)) - 1.0);
}

std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// A deterministic uniform number in [0, 1) for (seed, cell, k).
double unit(std::uint64_t seed, std::int64_t i, std::int64_t j, int k) {
  const std::uint64_t h = mix(seed ^ mix(std::uint64_t(i) * 0x9E3779B97F4A7C15ULL ^
                                         mix(std::uint64_t(j) + 0x632BE59BD9B4E019ULL * (k + 1))));
  return double(h >> 11) * 0x1.0p-53;
}

/// Stochastic pits: in each cell of the period grid, with probability 0.85, one pit at a random
/// place with a random radius (0.2-0.45 period) and depth (0.5-1 x depth).
double pits(const Vec2& p, double period, double depth, std::uint64_t seed) {
  const auto ci = std::int64_t(std::floor(p.x() / period));
  const auto cj = std::int64_t(std::floor(p.y() / period));
  double height = 0;
  for (std::int64_t i = ci - 1; i <= ci + 1; ++i) {
    for (std::int64_t j = cj - 1; j <= cj + 1; ++j) {
      if (unit(seed, i, j, 0) > 0.85) continue;
      const Vec2 centre((double(i) + unit(seed, i, j, 1)) * period,
                        (double(j) + unit(seed, i, j, 2)) * period);
      const double radius = (0.2 + 0.25 * unit(seed, i, j, 3)) * period;
      const double d = (0.5 + 0.5 * unit(seed, i, j, 4)) * depth;
      height = std::min(height, -cap((p - centre).norm(), radius, d));
    }
  }
  return height;
}

/// Fish scales: rows 0.7 period apart, every other row shifted by half a period, of discs of
/// radius 0.75 period hanging down from their centres; a lower row's scale lies over the one
/// above. Each scale is a dome from -depth at its rim to 0 at its centre, so that each rim is a
/// small step.
double scales(const Vec2& p, double period, double depth) {
  const double row_spacing = 0.7 * period, radius = 0.75 * period;
  const auto row = std::int64_t(std::floor(p.y() / row_spacing));
  for (std::int64_t j = row; j <= row + 2; ++j) {  // the lowest covering row is on top
    const double shift = (j % 2 != 0) ? 0.5 * period : 0.0;
    const double cy = double(j) * row_spacing;
    const double ci = std::round((p.x() - shift) / period);
    for (double i : {ci - 1, ci, ci + 1}) {
      const Vec2 centre(i * period + shift, cy);
      const double r = (p - centre).norm();
      if (r < radius && p.y() <= cy)
        return depth * (std::sqrt(1 - (r / radius) * (r / radius)) - 1);
    }
  }
  return -depth;
}

/// Smooth value noise: random heights in [-depth, 0] at the nodes of a grid of the given period,
/// blended by smoothstep, plus an octave at half the period and half the amplitude.
double value_noise(const Vec2& p, double period, double depth, std::uint64_t seed) {
  const auto octave = [&](double cell, int k) {
    const double x = p.x() / cell, y = p.y() / cell;
    const auto i = std::int64_t(std::floor(x)), j = std::int64_t(std::floor(y));
    const auto smooth = [](double t) { return t * t * (3 - 2 * t); };
    const double u = smooth(x - double(i)), v = smooth(y - double(j));
    const auto node = [&](std::int64_t a, std::int64_t b) { return unit(seed, a, b, k); };
    return (1 - v) * ((1 - u) * node(i, j) + u * node(i + 1, j)) +
           v * ((1 - u) * node(i, j + 1) + u * node(i + 1, j + 1));
  };
  return -depth * (2 * octave(period, 5) + octave(0.5 * period, 6)) / 3;
}

/// The texture kinds but two-textures at p (already in the pattern's frame).
double single_texture(TextureKind kind, const Vec2& p, double period, double depth,
                      std::uint64_t seed) {
  switch (kind) {
    case TextureKind::Dimples:
      return cap_grid(p, period, -depth);
    case TextureKind::Bumps:
      return cap_grid(p, period, depth);
    case TextureKind::Grooves:
      return grooves(p, period, depth);
    case TextureKind::Knurl:
      return knurl(p, period, depth);
    case TextureKind::Pits:
      return pits(p, period, depth, seed);
    case TextureKind::Scales:
      return scales(p, period, depth);
    case TextureKind::Noise:
      return value_noise(p, period, depth, seed);
    case TextureKind::TwoTextures:
      break;
  }
  return 0;
}

}  // namespace

double cap_grid(const Vec2& p, double period, double depth) {
  const Vec2 cell = (p / period).array().floor();
  const Vec2 centre = (cell.array() + 0.5) * period;
  return cap((p - centre).norm(), 0.38 * period, depth);
}

bool in_upper_region(const Vec2& p) {
  return p.y() > 0.42 * kPatchHeight + 3 * std::sin(3 * std::numbers::pi * p.x() / kPatchWidth);
}

double texture_height(const SceneSpec& spec, const Vec2& p, std::uint64_t seed) {
  const double period = spec.texture_period, depth = spec.texture_depth;
  Vec2 q = p;
  if (spec.texture_angle_deg != 0) {
    const double a = spec.texture_angle_deg * std::numbers::pi / 180;
    q = Vec2(std::cos(a) * p.x() + std::sin(a) * p.y(), -std::sin(a) * p.x() + std::cos(a) * p.y());
  }
  if (spec.texture == TextureKind::TwoTextures) {
    // 'Men': small bumps in the sky, coarser grooves on the floor.
    return in_upper_region(p) ? cap_grid(q, 0.75 * period, 0.7 * depth)
                              : grooves(q, 1.25 * period, depth);
  }
  return single_texture(spec.texture, q, period, depth, seed);
}

}  // namespace reliefseg::synth_detail
