#include "reliefseg/relief/relief_height.h"

#include <fmt/format.h>

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "relief_detail.h"
#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

double estimate_relief_height(const SnakeCurve& snake, const SurfaceMesh& mesh,
                              std::span<const int> labels, const VertexData<Vec3>& normals,
                              double radius) {
  if (!(radius > 0))
    throw InvalidInput(fmt::format("relief height radius {} is not positive", radius));
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(
        fmt::format("{} labels for a mesh of {} vertices", labels.size(), mesh.n_vertices()));
  }
  constexpr std::size_t kMinPerClass = 10;
  BoundedDijkstra dijkstra(mesh);
  std::vector<double> steps, relief;
  std::vector<Vertex> background;
  // At most 64 snaxels, evenly spread: the median needs no more.
  const std::size_t stride = std::max<std::size_t>(1, snake.size() / 64);
  for (std::size_t k = 0; k < snake.size(); k += stride) {
    const ClosestPoint& snaxel = snake.snaxels[k];
    background.clear();
    std::vector<Vertex> relief_vertices;
    for (const Reached& r : dijkstra.run(std::array{nearest_vertex(mesh, snaxel.point)}, radius)) {
      const int label = labels[r.vertex.idx()];
      if (label != 0 && label != 1) {
        throw InvalidInput(
            fmt::format("label {} of vertex {} is not 0 or 1", label, r.vertex.idx()));
      }
      (label ? relief_vertices : background).push_back(r.vertex);
    }
    if (background.size() < kMinPerClass || relief_vertices.size() < kMinPerClass) continue;
    // The background's least-squares plane, its normal on the side the vertex normals face.
    Vec3 centroid = Vec3::Zero(), facing = Vec3::Zero();
    for (Vertex v : background) centroid += mesh.position(v), facing += normals[v];
    centroid /= double(background.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (Vertex v : background) {
      const Vec3 d = mesh.position(v) - centroid;
      covariance += d * d.transpose();
    }
    Vec3 normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
    if (normal.dot(facing) < 0) normal = -normal;
    relief.clear();
    for (Vertex v : relief_vertices) relief.push_back((mesh.position(v) - centroid).dot(normal));
    // The relief's top, not its wall: its 90th percentile (10th for an engraving).
    const bool raised = detail::quantile(relief, 0.5) >= 0;
    steps.push_back(detail::quantile(relief, raised ? 0.9 : 0.1));
  }
  if (steps.empty()) {
    throw InvalidInput(fmt::format(
        "no snaxel has both relief and background within {:.4g} of it: the contour is too far "
        "from the relief to estimate its height",
        radius));
  }
  return detail::quantile(steps, 0.5);
}

}  // namespace reliefseg
