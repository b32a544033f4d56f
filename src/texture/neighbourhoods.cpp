#include "reliefseg/texture/neighbourhoods.h"

#include <algorithm>

namespace reliefseg {

BallCollector::BallCollector(const SurfaceMesh& mesh, Neighbourhood kind, double radius)
    : mesh_(mesh),
      kind_(kind),
      radius_(radius),
      dijkstra_(mesh),
      stamp_(kind == Neighbourhood::Euclidean ? mesh.n_vertices() : 0, 0) {}

const Balls& BallCollector::around(Vertex v) {
  const std::vector<Reached>* reached = nullptr;
  if (kind_ == Neighbourhood::Geodesic) {
    reached = &dijkstra_.run(std::array{v}, radius_);
  } else {
    // Flood through edges, keeping vertices inside the Euclidean ball.
    if (++run_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), run_ = 1;
    found_.clear();
    found_.push_back({v, 0.0});
    stamp_[v.idx()] = run_;
    const Vec3& centre = mesh_.position(v);
    for (std::size_t i = 0; i < found_.size(); ++i) {
      for (Halfedge h : mesh_.outgoing_halfedges(found_[i].vertex)) {
        const Vertex w = mesh_.to_vertex(h);
        if (stamp_[w.idx()] == run_) continue;
        stamp_[w.idx()] = run_;
        const double d = (mesh_.position(w) - centre).norm();
        if (d <= radius_) found_.push_back({w, d});
      }
    }
    std::stable_sort(found_.begin(), found_.end(),  // the centre stays first
                     [](const Reached& a, const Reached& b) { return a.distance < b.distance; });
    reached = &found_;
  }
  balls_.vertices.clear();
  balls_.end = {0, 0, 0};
  for (const Reached& r : *reached) {
    balls_.vertices.push_back(r.vertex);
    if (r.distance <= 0.25 * radius_) balls_.end[0] = balls_.vertices.size();
    if (r.distance <= 0.5 * radius_) balls_.end[1] = balls_.vertices.size();
  }
  balls_.end[2] = balls_.vertices.size();
  return balls_;
}

}  // namespace reliefseg
