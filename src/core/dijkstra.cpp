#include "reliefseg/core/dijkstra.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <functional>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

BoundedDijkstra::BoundedDijkstra(const SurfaceMesh& mesh)
    : mesh_(mesh),
      own_lengths_(edge_lengths(mesh)),
      lengths_(&own_lengths_),
      distance_(mesh.n_vertices()),
      stamp_(mesh.n_vertices(), 0) {}

BoundedDijkstra::BoundedDijkstra(const SurfaceMesh& mesh, const EdgeData<double>& edge_lengths)
    : mesh_(mesh),
      lengths_(&edge_lengths),
      distance_(mesh.n_vertices()),
      stamp_(mesh.n_vertices(), 0) {
  check_edge_lengths(mesh, edge_lengths, "Dijkstra");
}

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
    if (!s.vertex.is_valid() || v >= mesh_.n_vertices()) {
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
    for (Halfedge h : mesh_.outgoing_halfedges(Vertex(v))) {
      const Index w = mesh_.to_vertex(h).idx();
      const double dw = d + (*lengths_)[mesh_.edge(h)];
      if (dw > max_distance || (stamp_[w] == run_ && dw >= distance_[w])) continue;
      stamp_[w] = run_;
      distance_[w] = dw;
      heap_.emplace_back(dw, w);
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
  return reached_;
}

}  // namespace reliefseg
