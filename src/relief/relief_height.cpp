#include "reliefseg/relief/relief_height.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "relief_detail.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

/// The step and texture seen around one snaxel, or nothing if it does not see both classes.
class SnaxelStep {
 public:
  SnaxelStep(const SurfaceMesh& mesh, std::span<const int> labels, const VertexData<Vec3>& normals,
             double radius)
      : mesh_(mesh), labels_(labels), normals_(normals), radius_(radius), dijkstra_(mesh) {}

  std::optional<ReliefStep> at(const ClosestPoint& snaxel) {
    constexpr std::size_t kMinPerClass = 10;
    background_.clear();
    relief_.clear();
    for (const Reached& r :
         dijkstra_.run(std::array{nearest_vertex(mesh_, snaxel.point)}, radius_)) {
      const int label = labels_[r.vertex.idx()];
      if (label != 0 && label != 1) {
        throw InvalidInput(
            fmt::format("label {} of vertex {} is not 0 or 1", label, r.vertex.idx()));
      }
      (label ? relief_ : background_).push_back(r.vertex);
    }
    if (background_.size() < kMinPerClass || relief_.size() < kMinPerClass) return std::nullopt;
    const detail::Plane plane = detail::fit_plane(mesh_, background_, normals_);
    std::vector<double> relief, background;
    for (Vertex v : relief_) relief.push_back(plane.offset(mesh_.position(v)));
    // The texture over the background's quadric, not its plane, which keeps the base's
    // curvature over the ball (relief_height.h).
    const detail::Quadric quadric(mesh_, background_);
    for (Vertex v : background_) background.push_back(quadric.height(mesh_.position(v)));
    // The relief's top, not its wall: its 90th percentile, or its 10th for an engraving,
    // whichever lies farther from the plane. (Not the median's sign: where the classifier's
    // halo, at the background's height, is most of the relief-labelled vertices, the median
    // lies on the plane's wrong side as often as not.)
    const double top = detail::quantile(relief, 0.9), bottom = detail::quantile(relief, 0.1);
    return ReliefStep{
        .height = std::abs(top) >= std::abs(bottom) ? top : bottom,
        .texture = detail::quantile(background, 0.98) - detail::quantile(background, 0.02)};
  }

 private:
  const SurfaceMesh& mesh_;
  std::span<const int> labels_;
  const VertexData<Vec3>& normals_;
  double radius_;
  BoundedDijkstra dijkstra_;
  std::vector<Vertex> background_, relief_;
};

}  // namespace

ReliefStep estimate_relief_step(const SurfaceContext& at, std::span<const Contour> contours,
                                std::span<const int> labels, double radius) {
  const SurfaceMesh& mesh = at.mesh;
  if (!(radius > 0))
    throw InvalidInput(fmt::format("relief height radius {} is not positive", radius));
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(
        fmt::format("{} labels for a mesh of {} vertices", labels.size(), mesh.n_vertices()));
  }
  SnaxelStep step(mesh, labels, at.normals, radius);
  std::vector<double> heights, textures;
  std::vector<double> lengths;  // per snaxel seen: the length of contour it stands for
  for (const Contour& contour : contours) {
    const SnakeCurve& snake = contour.curve;
    // At most 64 snaxels per snake, evenly spread: the median needs no more.
    const std::size_t stride = std::max<std::size_t>(1, snake.size() / 64);
    const double length = curve_length(snake) / double((snake.size() + stride - 1) / stride);
    for (std::size_t k = 0; k < snake.size(); k += stride) {
      if (const std::optional<ReliefStep> s = step.at(snake.snaxels[k])) {
        heights.push_back(s->height);
        textures.push_back(s->texture);
        lengths.push_back(length);
      }
    }
  }
  if (heights.empty()) {
    throw InvalidInput(fmt::format(
        "no snaxel has both relief and background within {:.4g} of it: the contour is too far "
        "from the relief to estimate its height",
        radius));
  }
  std::vector<double> sorted = heights;
  const double h = detail::quantile(sorted, 0.5);
  double weak = 0, all = 0;
  for (std::size_t i = 0; i < heights.size(); ++i) {
    weak += heights[i] / h >= 0.5 ? 0 : lengths[i];
    all += lengths[i];
  }
  return {
      .height = h, .texture = detail::quantile(textures, 0.5), .weak = all > 0 ? weak / all : 0.0};
}

std::optional<Failure> check_step_along(const ReliefStep& step, double max_stepless) {
  if (!(step.weak > max_stepless)) return std::nullopt;
  return Failure{FailureReason::StepMissing,
                 fmt::format("along {:.0f}% of the contours no step of the relief lies across them "
                             "(at least half its height, {:.3g}; {:.0f}% allowed): the contour "
                             "does not follow the relief's foot there, it crossed the relief or "
                             "cut a part of it off",
                             100 * step.weak, 0.5 * std::abs(step.height), 100 * max_stepless)};
}

}  // namespace reliefseg
