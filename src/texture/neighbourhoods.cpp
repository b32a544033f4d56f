#include "reliefseg/texture/neighbourhoods.h"

#include <algorithm>
#include <utility>

namespace reliefseg {

namespace {
constexpr std::size_t kNone = std::size_t(-1);
}

BallCollector::BallCollector(const SurfaceMesh& mesh, Neighbourhood kind, double radius)
    : mesh_(mesh),
      kind_(kind),
      radius_(radius),
      dijkstra_(mesh),
      stamp_(kind == Neighbourhood::Euclidean ? mesh.n_vertices() : 0, 0) {}

std::span<const Balls> BallCollector::around(std::span<const Vertex> centres) {
  const std::size_t n = centres.size();
  if (kind_ == Neighbourhood::Euclidean) {
    for (std::size_t i = 0; i < n; ++i) euclidean(centres[i], balls_[i]);
    return {balls_.data(), n};
  }
  dijkstra_.run(centres, radius_);
  const std::span<const Index> reached = dijkstra_.reached();
  const std::array<double, 3> limits = {0.25 * radius_, 0.5 * radius_, radius_};
  for (auto& ring : rings_) ring.resize(reached.size());
  for (std::size_t lane = 0; lane < n; ++lane) {
    // Each vertex goes to ring 0-2, or 3 (outside the ball), in one pass without branches;
    // the centre is then put first.
    std::array<std::size_t, 4> count{};
    for (std::size_t i = 0; i < reached.size(); ++i) {
      const double d = dijkstra_.distance(i, int(lane));
      const std::size_t ring = std::size_t(d > limits[0]) + (d > limits[1]) + (d > limits[2]);
      rings_[ring][count[ring]++] = reached[i];
    }
    Balls& balls = balls_[lane];
    balls.vertices.assign(1, centres[lane]);
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::size_t i = 0; i < count[k]; ++i)
        if (rings_[k][i] != centres[lane].idx()) balls.vertices.emplace_back(rings_[k][i]);
      balls.end[k] = balls.vertices.size();
    }
  }
  return {balls_.data(), n};
}

void BallCollector::euclidean(Vertex centre, Balls& balls) {
  // Flood through edges, keeping vertices inside the Euclidean ball.
  if (++run_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), run_ = 1;
  found_.clear();
  found_.push_back({centre, 0.0});
  stamp_[centre.idx()] = run_;
  const Vec3& c = mesh_.position(centre);
  for (std::size_t i = 0; i < found_.size(); ++i) {
    for (Halfedge h : mesh_.outgoing_halfedges(found_[i].vertex)) {
      const Vertex w = mesh_.to_vertex(h);
      if (stamp_[w.idx()] == run_) continue;
      stamp_[w.idx()] = run_;
      const double d = (mesh_.position(w) - c).norm();
      if (d <= radius_) found_.push_back({w, d});
    }
  }
  // The centre stays first: its distance 0 is in the first group.
  const auto mid = std::stable_partition(
      found_.begin(), found_.end(), [&](const Reached& r) { return r.distance <= 0.25 * radius_; });
  std::stable_partition(mid, found_.end(),
                        [&](const Reached& r) { return r.distance <= 0.5 * radius_; });
  balls.vertices.clear();
  balls.end = {0, 0, 0};
  for (const Reached& r : found_) {
    balls.vertices.push_back(r.vertex);
    if (r.distance <= 0.25 * radius_) balls.end[0] = balls.vertices.size();
    if (r.distance <= 0.5 * radius_) balls.end[1] = balls.vertices.size();
  }
  balls.end[2] = balls.vertices.size();
}

std::vector<std::vector<std::size_t>> nearby_batches(const SurfaceMesh& mesh,
                                                     std::span<const Vertex> vertices) {
  constexpr std::size_t kFull = BallCollector::kBatch;
  // Per vertex: its first position in `vertices` while it waits for a group, else none.
  std::vector<std::size_t> waiting(mesh.n_vertices(), kNone);
  std::vector<std::size_t> repeated;  // positions of vertices given more than once
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    std::size_t& w = waiting[vertices[i].idx()];
    (w == kNone ? w : repeated.emplace_back()) = i;
  }
  std::vector<std::vector<std::size_t>> batches;
  for (std::size_t seed = 0; seed < vertices.size(); ++seed) {
    if (waiting[vertices[seed].idx()] != seed) continue;
    std::vector<std::size_t> batch{seed};
    waiting[vertices[seed].idx()] = kNone;
    for (std::size_t i = 0; i < batch.size() && batch.size() < kFull; ++i) {
      for (Halfedge h : mesh.outgoing_halfedges(vertices[batch[i]])) {
        std::size_t& w = waiting[mesh.to_vertex(h).idx()];
        if (w == kNone) continue;
        batch.push_back(std::exchange(w, kNone));
        if (batch.size() == kFull) break;
      }
    }
    batches.push_back(std::move(batch));
  }
  for (std::size_t i = 0; i < repeated.size(); i += kFull) {
    const auto first = repeated.begin() + std::ptrdiff_t(i);
    batches.emplace_back(first, first + std::ptrdiff_t(std::min(kFull, repeated.size() - i)));
  }
  return batches;
}

}  // namespace reliefseg
