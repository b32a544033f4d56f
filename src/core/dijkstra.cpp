#include "reliefseg/core/dijkstra.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <functional>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

VertexGraph::VertexGraph(const SurfaceMesh& mesh, const EdgeData<double>& edge_lengths) {
  check_edge_lengths(mesh, edge_lengths, "Dijkstra");
  offsets.assign(mesh.n_vertices() + 1, 0);
  arcs.reserve(mesh.n_halfedges());
  for (Vertex v : mesh.vertices()) {
    for (Halfedge h : mesh.outgoing_halfedges(v)) {
      arcs.push_back({mesh.to_vertex(h).idx(), edge_lengths[mesh.edge(h)]});
    }
    offsets[v.idx() + 1] = Index(arcs.size());
  }
}

BoundedDijkstra::BoundedDijkstra(const SurfaceMesh& mesh)
    : BoundedDijkstra(mesh, edge_lengths(mesh)) {}

BoundedDijkstra::BoundedDijkstra(const SurfaceMesh& mesh, const EdgeData<double>& edge_lengths)
    : graph_(mesh, edge_lengths), distance_(mesh.n_vertices()), stamp_(mesh.n_vertices(), 0) {}

const std::vector<Reached>& BoundedDijkstra::run(std::span<const Vertex> sources,
                                                 double max_distance) {
  std::vector<Reached> seeds;
  seeds.reserve(sources.size());
  for (Vertex s : sources) seeds.push_back({s, 0.0});
  return run(seeds, max_distance);
}

const std::vector<Reached>& BoundedDijkstra::run(std::span<const Reached> sources,
                                                 double max_distance) {
  if (++run_ == 0) {  // the stamp wrapped around: forget every old stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    run_ = 1;
  }
  reached_.clear();
  heap_.clear();
  const auto later = std::greater<>();
  for (const Reached& s : sources) {
    const Index v = s.vertex.idx();
    if (!s.vertex.is_valid() || v >= distance_.size()) {
      throw InvalidInput(fmt::format("source vertex {} out of range", v));
    }
    if (!(s.distance >= 0) || s.distance > max_distance) continue;
    if (stamp_[v] == run_ && distance_[v] <= s.distance) continue;  // a repeated source
    stamp_[v] = run_;
    distance_[v] = s.distance;
    heap_.emplace_back(s.distance, v);
  }
  std::make_heap(heap_.begin(), heap_.end(), later);
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const auto [d, v] = heap_.back();
    heap_.pop_back();
    if (d > distance_[v]) continue;  // a stale entry
    reached_.push_back({Vertex(v), d});
    for (Index k = graph_.offsets[v]; k < graph_.offsets[v + 1]; ++k) {
      const Index w = graph_.arcs[k].to;
      const double dw = d + graph_.arcs[k].length;
      if (dw > max_distance || (stamp_[w] == run_ && dw >= distance_[w])) continue;
      stamp_[w] = run_;
      distance_[w] = dw;
      heap_.emplace_back(dw, w);
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
  return reached_;
}

namespace {
constexpr int kBuckets = 32;
}

BatchedBoundedDijkstra::BatchedBoundedDijkstra(const SurfaceMesh& mesh)
    : graph_(mesh, edge_lengths(mesh)),
      stamp_(mesh.n_vertices(), 0),
      slot_(mesh.n_vertices(), 0),
      buckets_(kBuckets + 1) {}

Index BatchedBoundedDijkstra::new_slot(Index v) {
  stamp_[v] = run_;
  const Index s = Index(vertices_.size());
  slot_[v] = s;
  vertices_.push_back(v);
  if (lanes_.size() == s) lanes_.emplace_back(), bucket_of_.emplace_back();
  std::fill_n(lanes_[s].d, kLanes, std::numeric_limits<double>::infinity());
  bucket_of_[s] = -1;
  return s;
}

void BatchedBoundedDijkstra::run(std::span<const Vertex> sources, double max_distance) {
  if (sources.empty() || sources.size() > std::size_t(kLanes))
    throw InvalidInput(fmt::format("{} sources for {} lanes", sources.size(), kLanes));
  if (!(max_distance > 0) || !std::isfinite(max_distance))
    throw InvalidInput(
        fmt::format("ball radius must be positive and finite, got {}", max_distance));
  if (++run_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    run_ = 1;
  }
  vertices_.clear();
  for (std::size_t lane = 0; lane < sources.size(); ++lane) {
    const Vertex v = sources[lane];
    if (!v.is_valid() || v.idx() >= stamp_.size())
      throw InvalidInput(fmt::format("source vertex {} out of range", v.idx()));
    const Index s = slot(v.idx());
    lanes_[s].d[lane] = 0;
    if (bucket_of_[s] != 0) bucket_of_[s] = 0, buckets_[0].push_back(s);
  }
  // Delta-stepping: a vertex waits in the bucket of the smallest distance that improved since
  // it was last relaxed; relaxing it can only queue vertices in this bucket or later ones, so
  // the buckets are emptied in order, the current one until nothing more joins it.
  const double per_bucket = kBuckets / max_distance;
  for (int b = 0; b <= kBuckets; ++b) {
    std::vector<Index>& bucket = buckets_[std::size_t(b)];
    for (std::size_t i = 0; i < bucket.size(); ++i) {
      const Index u = bucket[i];
      if (bucket_of_[u] != b) continue;  // relaxed already, or moved to an earlier bucket
      bucket_of_[u] = -1;
      const Lanes from = lanes_[u];
      const Index v = vertices_[u];
      for (Index k = graph_.offsets[v]; k < graph_.offsets[v + 1]; ++k) {
        const double length = graph_.arcs[k].length;
        const Index w = slot(graph_.arcs[k].to);
        constexpr double kFar = std::numeric_limits<double>::infinity();
        Lanes& to = lanes_[w];
        double improved = kFar;
#pragma omp simd reduction(min : improved)
        for (int lane = 0; lane < kLanes; ++lane) {
          const double d = from.d[lane] + length;
          const double old = to.d[lane];
          improved = std::min(improved, d + (d < old ? 0.0 : kFar));  // fewer ops than a select
          to.d[lane] = std::min(d, old);
        }
        // Distances beyond the radius are kept (they are upper bounds, and cheaper than a
        // clamp), but only vertices improved within it are queued.
        if (!(improved <= max_distance)) continue;
        const int into = int(improved * per_bucket);
        if (bucket_of_[w] >= 0 && bucket_of_[w] <= into) continue;
        bucket_of_[w] = into;
        buckets_[std::size_t(into)].push_back(w);
      }
    }
    bucket.clear();
  }
}

}  // namespace reliefseg
