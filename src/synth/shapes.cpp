#include "shapes.h"

#include "reliefseg/synth/primitives.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <span>

namespace reliefseg::synth_detail {

namespace {

double circle(const Vec2& p, const Vec2& c, double r) {
  return (p - c).norm() - r;
}

/// Distance to segment ab minus r: a stroke of half-width r.
double capsule(const Vec2& p, const Vec2& a, const Vec2& b, double r) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm() - r;
}

/// Axis-aligned ellipse; exact on the outline, scaled distance elsewhere.
double ellipse(const Vec2& p, const Vec2& c, const Vec2& axes) {
  const Vec2 q = (p - c).cwiseQuotient(axes);
  return (q.norm() - 1) * axes.minCoeff();
}

/// Counter-clockwise convex polygon: the distance to its outline, negative inside.
double convex(const Vec2& p, std::initializer_list<Vec2> corners) {
  const std::span<const Vec2> v(corners.begin(), corners.size());  // no copy per evaluation
  double to_line = -1e300, to_outline = 1e300;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2 e = v[(i + 1) % v.size()] - a;
    to_line = std::max(to_line, Vec2(e.y(), -e.x()).normalized().dot(p - a));
    to_outline = std::min(to_outline, capsule(p, a, a + e, 0));
  }
  return to_line > 0 ? to_outline : -to_outline;
}

/// A polyline drawn with a round pen of half-width r.
double stroke(const Vec2& p, std::initializer_list<Vec2> points, double r) {
  const std::span<const Vec2> v(points.begin(), points.size());
  double d = 1e300;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) d = std::min(d, capsule(p, v[i], v[i + 1], r));
  return d;
}

double bird(const Vec2& p) {
  const double body = ellipse(p, {48, 40}, {16, 10});
  const double head = circle(p, {66, 50}, 6.5);
  const double neck = capsule(p, {58, 44}, {64, 49}, 4);
  const double beak = convex(p, {{71, 47}, {80, 50}, {71, 53}});
  const double tail = convex(p, {{36, 36}, {34, 46}, {17, 53}, {21, 40}});
  const double legs =
      std::min(capsule(p, {45, 31}, {43, 19}, 0.9), capsule(p, {52, 31}, {54, 19}, 0.9));
  const double branch = capsule(p, {12, 18}, {88, 16}, 1.6);
  return std::min({body, head, neck, beak, tail, legs, branch});
}

double figure(const Vec2& p, const Vec2& centre, double scale) {
  const Vec2 q = (p - centre) / scale;  // the figure is drawn about (0, 0)
  const double head = circle(q, {0, 22}, 6);
  const double torso = capsule(q, {0, 13}, {0, -5}, 6);
  const double arms = std::min(capsule(q, {0, 11}, {-14, 21}, 2), capsule(q, {0, 11}, {14, 23}, 2));
  const double legs =
      std::min(capsule(q, {0, -5}, {-10, -25}, 2.5), capsule(q, {0, -5}, {10, -25}, 2.5));
  return std::min({head, torso, arms, legs}) * scale;
}

double letters(const Vec2& p) {
  const double r = 2.2;
  const double R =
      std::min({stroke(p, {{22, 15}, {22, 55}}, r),
                stroke(p, {{22, 55}, {34, 55}, {39, 49}, {38, 41}, {34, 37}, {22, 37}}, r),
                stroke(p, {{30, 37}, {40, 15}}, r)});
  const double S = stroke(p,
                          {{74, 52},
                           {68, 56},
                           {58, 55},
                           {54, 49},
                           {57, 42},
                           {70, 36},
                           {74, 28},
                           {70, 19},
                           {60, 16},
                           {53, 20}},
                          r);
  return std::min(R, S);
}

double band(const Vec2& p) {
  const double centre = 35 + 8 * std::sin(2 * std::numbers::pi * p.x() / kPatchWidth);
  return std::abs(p.y() - centre) - 9;
}

}  // namespace

SurfaceMesh make_patch(std::size_t vertices, std::uint64_t seed) {
  const int nx =
      std::max(2, int(std::lround(std::sqrt(double(vertices) * kPatchWidth / kPatchHeight))));
  const int ny = std::max(2, int(std::lround(double(vertices) / nx)));
  return make_plane({.nx = nx - 1,
                     .ny = ny - 1,
                     .width = kPatchWidth,
                     .height = kPatchHeight,
                     .jitter = 0.3,
                     .seed = seed});
}

BasePoint base_point(SceneBase base, const Vec2& p) {
  const double u = p.x() - kPatchWidth / 2, v = p.y();
  switch (base) {
    case SceneBase::Plane:
      return {Vec3(p.x(), v, 0), Vec3(0, 0, 1)};
    case SceneBase::Cylinder: {  // a pen holder of radius 35, unrolled isometrically
      const double radius = 35, angle = u / radius;
      const Vec3 n(std::sin(angle), 0, std::cos(angle));
      return {radius * n + Vec3(0, v, 0), n};
    }
    case SceneBase::Vase: {  // radius 30 +- 6 along the axis y
      const double w = std::numbers::pi * v / kPatchHeight;
      const double rho = 30 + 6 * std::sin(1.4 * w + 0.3);
      const double slope = 6 * std::cos(1.4 * w + 0.3) * 1.4 * std::numbers::pi / kPatchHeight;
      const double angle = u / 30;
      const Vec3 radial(std::sin(angle), 0, std::cos(angle));
      return {rho * radial + Vec3(0, v, 0), Vec3(radial - slope * Vec3(0, 1, 0)).normalized()};
    }
    case SceneBase::FreeForm: {  // z = 5 sin(a x + 0.4) cos(b y - 0.3) + 3 sin(c (x + y))
      constexpr double a = 2 * std::numbers::pi / 160, b = 2 * std::numbers::pi / 140,
                       c = 2 * std::numbers::pi / 120;
      const double x = p.x();
      const double z =
          5 * std::sin(a * x + 0.4) * std::cos(b * v - 0.3) + 3 * std::sin(c * (x + v));
      const double zx =
          5 * a * std::cos(a * x + 0.4) * std::cos(b * v - 0.3) + 3 * c * std::cos(c * (x + v));
      const double zy =
          -5 * b * std::sin(a * x + 0.4) * std::sin(b * v - 0.3) + 3 * c * std::cos(c * (x + v));
      return {Vec3(x, v, z), Vec3(-zx, -zy, 1).normalized()};
    }
  }
  return {};
}

double shape_distance(ReliefShape shape, const Vec2& p) {
  switch (shape) {
    case ReliefShape::Bird:
      return bird(p);
    case ReliefShape::Figure:
      return figure(p, {50, 35}, 0.9);
    case ReliefShape::TwoFigures:
      return std::min(figure(p, {29, 36}, 0.85), figure(p, {71, 36}, 0.85));
    case ReliefShape::Letters:
      return letters(p);
    case ReliefShape::Band:
      return band(p);
  }
  return 1e300;
}

}  // namespace reliefseg::synth_detail
