#pragma once

#include <functional>
#include <vector>

#include "reliefseg/parts/fs_remeshing.h"

namespace reliefseg {

/// One level of the feature-sensitive hierarchy and its maps (paper 001 §4).
struct FsLevel {
  FsMesh mesh;
  /// Per face, the face of the next coarser level it is one of the 4 children of (face f's
  /// children are 4f .. 4f+3, the middle one last); empty on the coarsest level. A coarser
  /// level's vertex keeps its id here; the vertex on coarse edge e has id n_vertices + e.
  std::vector<Index> parent;
  /// Per face, the input face nearest its centroid.
  std::vector<Index> input_face;
  /// Per input face, its face on this level: on the finest level the face nearest its
  /// centroid, on coarser ones that face's ancestor, so that maps through the levels agree
  /// exactly (a direct projection onto a coarse level agrees with it up to neighbouring faces:
  /// `closest_faces(input, level.mesh.mesh)`).
  std::vector<Index> face_of_input;
  /// To build this level: the remeshing for the coarsest, subdivision and relaxation for the
  /// others (not the maps).
  double seconds = 0;
};

struct FsHierarchyOptions {
  int levels = 1;             ///< finer levels above the coarsest (the paper: 1-3)
  int relaxation_sweeps = 4;  ///< spring-energy descent steps per new vertex and level
  /// Called after each level is built with (level, levels); the library never prints.
  std::function<void(int, int)> progress;
};

struct FsHierarchy {
  std::vector<FsLevel> levels;  ///< coarsest first
};

/// The remeshing hierarchy (paper 001 §4): each finer level splits every triangle of the
/// previous one into 4 at its edges' midpoints projected onto the input (in R^3), keeps the
/// coarser vertices fixed and relaxes the new ones to a minimum of the spring energy
/// sum |x_s - y_s|^2 over their edges in R^6, each vertex moving on the input surface by
/// Newton steps towards its neighbours' centroid with Armijo step control. Every level gets
/// the face maps to and from the input.
/// \throw InvalidInput if levels < 0, relaxation_sweeps < 0, or the finest level would have
///        more faces than max_remeshed_faces (parts/fs_remeshing.h).
FsHierarchy fs_hierarchy(const SurfaceMesh& input, const FsRemeshing& coarsest,
                         const FsHierarchyOptions& options = {});
/// The same on the mesh `input` searches, sharing its tree.
FsHierarchy fs_hierarchy(const ClosestPointQuery& input, const FsRemeshing& coarsest,
                         const FsHierarchyOptions& options = {});

/// Checks before any remeshing that `levels` finer levels above `coarsest_faces` triangles stay
/// within max_remeshed_faces(input_faces). \throw InvalidInput naming the counts.
void check_hierarchy_faces(std::size_t input_faces, std::size_t coarsest_faces, int levels);

}  // namespace reliefseg
