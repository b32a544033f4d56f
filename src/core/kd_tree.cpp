#include "reliefseg/core/kd_tree.h"

#include <cmath>
#include <nanoflann.hpp>

#include "reliefseg/core/errors.h"

namespace reliefseg {

struct VertexKdTree::Impl {
  struct Cloud {
    std::vector<Vec3> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][int(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                   Cloud, 3, Index>;

  Cloud cloud;
  Tree tree;

  explicit Impl(std::vector<Vec3> points)
      : cloud{std::move(points)}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

VertexKdTree::VertexKdTree(const SurfaceMesh& mesh)
    : impl_(std::make_unique<Impl>(mesh.positions().raw())) {}
VertexKdTree::VertexKdTree(std::vector<Vec3> points)
    : impl_(std::make_unique<Impl>(std::move(points))) {}
VertexKdTree::~VertexKdTree() = default;
VertexKdTree::VertexKdTree(VertexKdTree&&) noexcept = default;
VertexKdTree& VertexKdTree::operator=(VertexKdTree&&) noexcept = default;

Neighbour VertexKdTree::nearest(const Vec3& p) const {
  if (impl_->cloud.points.empty()) throw InvalidInput("nearest vertex of a mesh without vertices");
  return k_nearest(p, 1).front();
}

std::vector<Neighbour> VertexKdTree::k_nearest(const Vec3& p, std::size_t k) const {
  k = std::min(k, impl_->cloud.points.size());
  std::vector<Index> ids(k);
  std::vector<double> squared(k);
  k = impl_->tree.knnSearch(p.data(), k, ids.data(), squared.data());
  std::vector<Neighbour> result(k);
  for (std::size_t i = 0; i < k; ++i) result[i] = {Vertex(ids[i]), std::sqrt(squared[i])};
  return result;
}

std::vector<Neighbour> VertexKdTree::within_radius(const Vec3& p, double radius) const {
  std::vector<std::pair<Index, double>> matches;
  nanoflann::SearchParams params;
  params.sorted = true;
  impl_->tree.radiusSearch(p.data(), radius * radius, matches, params);
  std::vector<Neighbour> result(matches.size());
  for (std::size_t i = 0; i < matches.size(); ++i) {
    result[i] = {Vertex(matches[i].first), std::sqrt(matches[i].second)};
  }
  return result;
}

}  // namespace reliefseg
