#pragma once

#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "reliefseg/core/surface_point.h"

namespace reliefseg {

struct ClosestPoint {
  SurfacePoint point;   ///< face and barycentric coordinates, all in [0, 1]
  Vec3 position;        ///< the point in R^3
  double distance = 0;  ///< from the query, in model units
};

/// Exact closest point on the mesh surface, through a bounding-volume hierarchy of the faces;
/// used to snap user-given 3D points (spots, contours) to the surface. Holds a reference to the
/// mesh, which must outlive it and not move; queries are thread-safe.
class ClosestPointQuery {
 public:
  /// \throw InvalidInput if the mesh has no faces.
  explicit ClosestPointQuery(const SurfaceMesh& mesh);

  const SurfaceMesh& mesh() const { return mesh_; }

  ClosestPoint closest(const Vec3& p) const;
  /// Same, starting from face `hint` (a face near p, such as the last answer for a point that
  /// moved a little): the search then prunes most of the tree at once.
  ClosestPoint closest(const Vec3& p, Face hint) const;
  /// The nearest point to p on the faces reached from `start` by stepping to a nearer
  /// edge-adjacent face (or, when the nearest point is a corner of the current face, a nearer
  /// face around that corner) until none is nearer: a local search, without the tree, that
  /// finds the closest point when p lies near the surface around `start` (points stepped a
  /// little along it) and may stop at a local minimum otherwise.
  ClosestPoint closest_near(const Vec3& p, Face start) const;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    Index first = 0;  ///< leaf: first entry in faces_; inner: index of the left child
    Index count = 0;  ///< leaf: number of faces; 0 for an inner node (right child = left + 1)
  };
  struct Entry;  ///< a face and its centroid, while the tree is built
  /// Builds the subtree of `node` over entries [begin, end), its descendants from `children` on;
  /// `descendants` holds the node count under a node by its face count.
  void build(Index node, Index children, Index begin, Index end, std::vector<Entry>& entries,
             const std::unordered_map<Index, Index>& descendants);

  ClosestPoint search(const Vec3& p, ClosestPoint best) const;
  ClosestPoint on_face(const Vec3& p, Face f) const;  ///< the nearest point of f

  const SurfaceMesh& mesh_;
  std::vector<Face> faces_;
  std::vector<std::array<Vertex, 3>> corners_;  ///< of faces_[i], for the leaves' tests
  std::vector<Node> nodes_;
};

/// The mesh's border (its boundary edges) as segments: where the ends of open contours lie and
/// slide. A linear scan per query, for the few points that need it.
class MeshBorder {
 public:
  explicit MeshBorder(const SurfaceMesh& mesh);
  bool empty() const { return segments_.empty(); }
  /// The nearest point to p on the border; p itself when the mesh has none.
  Vec3 nearest(const Vec3& p) const;
  /// Whether p lies on the border, within `tolerance`.
  bool contains(const Vec3& p, double tolerance) const {
    return !empty() && (nearest(p) - p).norm() <= tolerance;
  }

 private:
  std::vector<std::pair<Vec3, Vec3>> segments_;
};

/// For each face of `from`, the face of `onto` nearest its centroid: how faces of one mesh of
/// a surface map to another mesh of it. \throw InvalidInput if `onto` has no faces.
std::vector<Index> closest_faces(const SurfaceMesh& from, const SurfaceMesh& onto);
/// Same with the query of the mesh mapped onto, for a caller that has one already.
std::vector<Index> closest_faces(const SurfaceMesh& from, const ClosestPointQuery& onto);

}  // namespace reliefseg
