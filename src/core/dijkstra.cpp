#include "reliefseg/core/dijkstra.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <functional>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

BoundedDijkstra::BoundedDijkstra(const SurfaceMesh& mesh)
    : distance_(mesh.n_vertices()), stamp_(mesh.n_vertices(), 0) {
  build_adjacency(mesh, edge_lengths(mesh));
}

BoundedDijkstra::BoundedDijkstra(const SurfaceMesh& mesh, const EdgeData<double>& edge_lengths)
    : distance_(mesh.n_vertices()), stamp_(mesh.n_vertices(), 0) {
  check_edge_lengths(mesh, edge_lengths, "Dijkstra");
  build_adjacency(mesh, edge_lengths);
}

void BoundedDijkstra::build_adjacency(const SurfaceMesh& mesh, const EdgeData<double>& lengths) {
  offsets_.assign(mesh.n_vertices() + 1, 0);
  neighbours_.reserve(mesh.n_halfedges());
  lengths_.reserve(mesh.n_halfedges());
  for (Vertex v : mesh.vertices()) {
    for (Halfedge h : mesh.outgoing_halfedges(v)) {
      neighbours_.push_back(mesh.to_vertex(h).idx());
      lengths_.push_back(lengths[mesh.edge(h)]);
    }
    offsets_[v.idx() + 1] = Index(neighbours_.size());
  }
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
    for (Index k = offsets_[v]; k < offsets_[v + 1]; ++k) {
      const Index w = neighbours_[k];
      const double dw = d + lengths_[k];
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
