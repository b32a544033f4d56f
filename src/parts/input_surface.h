#pragma once

#include <optional>
#include <vector>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/core/kd_tree.h"
#include "reliefseg/parts/fs_embedding.h"

namespace reliefseg::detail {

/// The input surface a feature-sensitive mesh lives on: projection of points onto it (and onto
/// its boundary, for vertices of boundary edges) and the R^6 point of any surface point. Holds
/// references to the closest-point query (and its mesh) and the embedding, which must outlive
/// it; queries are thread-safe.
class InputSurface {
 public:
  /// On the mesh `input` searches (its tree shared, not built again).
  InputSurface(const ClosestPointQuery& input, const FsEmbedding& embedding);

  const SurfaceMesh& mesh() const { return mesh_; }
  const FsEmbedding& embedding() const { return embedding_; }
  const ClosestPointQuery& query() const { return query_; }

  /// The closest point of the surface to p; `hint` is a face near p (see ClosestPointQuery).
  SurfacePoint project(const Vec3& p, Face hint) const { return query_.closest(p, hint).point; }
  /// The closest point to p on the boundary segments next to the few boundary vertices
  /// nearest p; requires the mesh to have a boundary.
  SurfacePoint project_to_boundary(const Vec3& p) const;
  Vec3 position(const SurfacePoint& p) const { return reliefseg::position(mesh_, p); }
  Vec6 point(const SurfacePoint& p) const { return embedding_.point(mesh_, p); }

  /// A point of the plane of p's face and its image under the face's linear map to R^6.
  struct PlanePoint {
    Vec3 position;
    Vec6 point;
  };
  /// The point of the plane of p's face whose R^6 image (by the face's linear map) is nearest
  /// `target`: the Gauss-Newton step of the relaxations. None for a degenerate face.
  std::optional<PlanePoint> nearest_in_face_plane(const SurfacePoint& p, const Vec6& target) const;

 private:
  const SurfaceMesh& mesh_;
  const FsEmbedding& embedding_;
  const ClosestPointQuery& query_;
  std::vector<Halfedge> boundary_;  ///< the outgoing boundary halfedge of each boundary vertex
  VertexKdTree boundary_tree_;      ///< over the from-vertices of boundary_
};

}  // namespace reliefseg::detail
