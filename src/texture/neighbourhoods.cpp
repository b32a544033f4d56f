#include "reliefseg/texture/neighbourhoods.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace reliefseg {

namespace {
constexpr std::size_t kNone = std::size_t(-1);
}

BallCollector::BallCollector(const SurfaceMesh& mesh, Neighbourhood kind, double radius)
    : mesh_(mesh),
      kind_(kind),
      limits_{0.25 * radius, 0.5 * radius, radius},
      stamp_(kind == Neighbourhood::Euclidean ? mesh.n_vertices() : 0, 0) {
  if (kind == Neighbourhood::Geodesic) dijkstra_.emplace(mesh);
}

void BallCollector::collect(std::span<const Vertex> centres) {
  assert(!centres.empty() && centres.size() <= std::size_t(kBatch));
  centres_.assign(centres.begin(), centres.end());
  if (kind_ == Neighbourhood::Geodesic) return dijkstra_->run(centres, limits_[2]);
  for (std::size_t i = 0; i < centres.size(); ++i) euclidean(centres[i], balls_[i]);
}

std::span<const Balls> BallCollector::balls() {
  const std::size_t n = centres_.size();
  if (kind_ == Neighbourhood::Euclidean) return {balls_.data(), n};
  const std::span<const Index> reached = dijkstra_->reached();
  for (auto& ring : rings_) ring.resize(reached.size());
  for (std::size_t lane = 0; lane < n; ++lane) {
    // Each vertex goes to ring 0-2, or 3 (outside the ball), in one pass without branches;
    // the centre is then put first.
    std::array<std::size_t, 4> count{};
    for (std::size_t i = 0; i < reached.size(); ++i) {
      const double d = dijkstra_->distances(i)[lane];
      const std::size_t ring = std::size_t(d > limits_[0]) + (d > limits_[1]) + (d > limits_[2]);
      rings_[ring][count[ring]++] = reached[i];
    }
    Balls& balls = balls_[lane];
    balls.vertices.assign(1, centres_[lane]);
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::size_t i = 0; i < count[k]; ++i)
        if (rings_[k][i] != centres_[lane].idx()) balls.vertices.emplace_back(rings_[k][i]);
      balls.end[k] = balls.vertices.size();
    }
  }
  return {balls_.data(), n};
}

void BallCollector::moments(const VertexData<double>& values, bool squares,
                            std::span<Moments> out) {
  const std::size_t n = centres_.size();
  assert(out.size() >= n);
  if (kind_ == Neighbourhood::Euclidean) {
    for (std::size_t i = 0; i < n; ++i) {
      const Balls& balls = balls_[i];
      out[i] = {};
      for (std::size_t j = 0; j < balls.vertices.size(); ++j) {
        for (std::size_t k = 0; k < 3; ++k)
          if (j < balls.end[k]) out[i][k].add(values[balls.vertices[j]]);
      }
    }
    return;
  }
  const std::span<const Index> reached = dijkstra_->reached();
  values_.resize(reached.size());
  for (std::size_t i = 0; i < reached.size(); ++i) values_[i] = values.raw()[reached[i]];
  for (std::size_t first = 0; first < n; first += kChunk) {
    if (squares)
      add_lanes<true>(first, out.subspan(first, std::min(n - first, kChunk)));
    else
      add_lanes<false>(first, out.subspan(first, std::min(n - first, kChunk)));
  }
}

template <bool kSquares>
void BallCollector::add_lanes(std::size_t first, std::span<Moments> out) const {
  // The accumulators of kChunk lanes fit in registers; each reached vertex adds its value to
  // the balls whose limit its distance is within, by selects (so the lane loop vectorises).
  alignas(16) double count[3][kChunk] = {}, sum[3][kChunk] = {}, sum_sq[3][kChunk] = {};
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const double x = values_[i], xx = x * x;
    const double* d = dijkstra_->distances(i).data() + first;
#pragma omp simd
    for (std::size_t lane = 0; lane < kChunk; ++lane) {
      const bool in0 = d[lane] <= limits_[0], in1 = d[lane] <= limits_[1],
                 in2 = d[lane] <= limits_[2];
      count[0][lane] += in0 ? 1.0 : 0.0;
      count[1][lane] += in1 ? 1.0 : 0.0;
      count[2][lane] += in2 ? 1.0 : 0.0;
      sum[0][lane] += in0 ? x : 0.0;
      sum[1][lane] += in1 ? x : 0.0;
      sum[2][lane] += in2 ? x : 0.0;
      if constexpr (kSquares) {
        sum_sq[0][lane] += in0 ? xx : 0.0;
        sum_sq[1][lane] += in1 ? xx : 0.0;
        sum_sq[2][lane] += in2 ? xx : 0.0;
      }
    }
  }
  for (std::size_t lane = 0; lane < out.size(); ++lane) {
    for (std::size_t k = 0; k < 3; ++k)
      out[lane][k] = {.count = count[k][lane], .sum = sum[k][lane], .sum_sq = sum_sq[k][lane]};
  }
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
      if (d <= limits_[2]) found_.push_back({w, d});
    }
  }
  // The centre stays first: its distance 0 is in the first group.
  const auto mid = std::stable_partition(
      found_.begin(), found_.end(), [&](const Reached& r) { return r.distance <= limits_[0]; });
  std::stable_partition(mid, found_.end(),
                        [&](const Reached& r) { return r.distance <= limits_[1]; });
  balls.vertices.clear();
  balls.end = {0, 0, 0};
  for (const Reached& r : found_) {
    balls.vertices.push_back(r.vertex);
    if (r.distance <= limits_[0]) balls.end[0] = balls.vertices.size();
    if (r.distance <= limits_[1]) balls.end[1] = balls.vertices.size();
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
