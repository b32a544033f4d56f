#include "reliefseg/parts/boundary_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"
#include "reliefseg/synth/primitives.h"

namespace reliefseg {
namespace {

double cut_length(const SurfaceMesh& m, const std::vector<int>& labels) {
  double length = 0;
  for (Edge e : m.edges()) {
    const Face f = m.face(m.halfedge(e, 0)), g = m.face(m.halfedge(e, 1));
    if (f.is_valid() && g.is_valid() && labels[f.idx()] != labels[g.idx()]) {
      const Halfedge h = m.halfedge(e, 0);
      length += (m.position(m.to_vertex(h)) - m.position(m.from_vertex(h))).norm();
    }
  }
  return length;
}

/// Connected pieces per label (across edges).
std::map<int, int> pieces(const SurfaceMesh& m, const std::vector<int>& labels) {
  std::vector<char> seen(m.n_faces(), 0);
  std::map<int, int> count;
  for (Face start : m.faces()) {
    if (seen[start.idx()]) continue;
    ++count[labels[start.idx()]];
    std::vector<Face> stack{start};
    seen[start.idx()] = 1;
    while (!stack.empty()) {
      const Face f = stack.back();
      stack.pop_back();
      for (Face g : m.face_neighbours(f)) {
        if (g.is_valid() && !seen[g.idx()] && labels[g.idx()] == labels[f.idx()]) {
          seen[g.idx()] = 1;
          stack.push_back(g);
        }
      }
    }
  }
  return count;
}

std::vector<int> label_by(const SurfaceMesh& m, const auto& rule) {
  std::vector<int> labels(m.n_faces());
  for (Face f : m.faces()) labels[f.idx()] = rule(face_centroid(m, f));
  return labels;
}

std::size_t count(const std::vector<int>& labels, int label) {
  return std::size_t(std::count(labels.begin(), labels.end(), label));
}

TEST(BoundarySmoothing, StraightensARaggedCutBetweenFixedEnds) {
  const SurfaceMesh plane = make_plane({.nx = 60, .ny = 60, .jitter = 0.3});
  // x = 0.5 with a ragged offset of up to 2.5 cells, changing every few rows.
  const std::vector<int> ragged = label_by(plane, [](const Vec3& c) {
    const double offset = 0.04 * std::sin(37 * std::floor(c.y() * 15));
    return c.x() < 0.5 + offset ? 0 : 1;
  });
  const BoundarySmoothingResult r =
      smooth_boundaries(plane, fs_embedding(plane), ragged, {.band_rings = 4});
  ASSERT_EQ(r.labels.size(), plane.n_faces());
  EXPECT_EQ(r.segments, 1u);
  EXPECT_EQ(r.branching_vertices, 2u) << "the cut's ends on the border";
  EXPECT_GT(r.faces_changed, 0u);
  const double before = cut_length(plane, ragged), after = cut_length(plane, r.labels);
  EXPECT_LT(after, 0.75 * before);
  EXPECT_LT(after, 1.15) << "close to the straight cut of length 1";
  EXPECT_EQ(pieces(plane, r.labels), (std::map<int, int>{{0, 1}, {1, 1}}));
  EXPECT_NEAR(double(count(r.labels, 0)), double(count(ragged, 0)), 0.03 * plane.n_faces());
}

// Vertices round which a region's faces form more than one fan: where it touches itself.
std::size_t pinches(const SurfaceMesh& m, const std::vector<int>& labels) {
  std::size_t n = 0;
  for (Vertex v : m.vertices()) {
    if (m.is_boundary(v)) continue;
    const std::vector<Face> around = m.incident_faces(v);
    std::map<int, int> changes;  // per label, how often the label starts a run round v
    for (std::size_t i = 0; i < around.size(); ++i) {
      const int l = labels[around[i].idx()];
      if (labels[around[(i + around.size() - 1) % around.size()].idx()] != l) ++changes[l];
    }
    for (const auto& [label, runs] : changes) n += runs > 1;
  }
  return n;
}

// Mapped onto a finer mesh, a cut touches itself every few vertices (a region's faces meet at a
// vertex from two sides): those vertices are not ends of pieces, so the ragged cut below is
// still one piece from border to border, straightened as a whole.
TEST(BoundarySmoothing, ACutThatTouchesItselfIsOnePiece) {
  const SurfaceMesh plane = make_plane({.nx = 60, .ny = 60, .jitter = 0.3});
  const std::vector<int> toothed = label_by(plane, [](const Vec3& c) {
    return c.x() < 0.5 + 0.012 * std::sin(260 * c.y()) + 0.03 * std::sin(9 * c.y()) ? 0 : 1;
  });
  ASSERT_GT(pinches(plane, toothed), 3u);
  const BoundarySmoothingResult r =
      smooth_boundaries(plane, fs_embedding(plane), toothed, {.band_rings = 4});
  EXPECT_EQ(r.segments, 1u);
  EXPECT_EQ(r.branching_vertices, 2u) << "the cut's ends on the border";
  EXPECT_LT(cut_length(plane, r.labels), 0.8 * cut_length(plane, toothed));
  EXPECT_EQ(pinches(plane, r.labels), 0u);
  EXPECT_EQ(pieces(plane, r.labels), (std::map<int, int>{{0, 1}, {1, 1}}));
}

TEST(BoundarySmoothing, KeepsBranchingVerticesWhereThreeRegionsMeet) {
  const SurfaceMesh plane = make_plane({.nx = 60, .ny = 60, .jitter = 0.3});
  // Three sectors about the centre, their borders ragged.
  const std::vector<int> sectors = label_by(plane, [](const Vec3& c) {
    const Vec3 d = c - Vec3(0.5, 0.5, 0);
    const double a =
        std::atan2(d.y(), d.x()) + 0.12 * std::sin(30 * d.norm()) * std::min(1.0, d.norm() / 0.1);
    return (int(std::floor((a + std::numbers::pi) / (2 * std::numbers::pi / 3))) % 3 + 3) % 3;
  });
  ASSERT_EQ(pieces(plane, sectors), (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}}));
  const BoundarySmoothingResult r = smooth_boundaries(plane, fs_embedding(plane), sectors);
  EXPECT_GE(r.branching_vertices, 4u) << "the centre and the three ends on the border";
  EXPECT_LT(cut_length(plane, r.labels), cut_length(plane, sectors));
  EXPECT_EQ(pieces(plane, r.labels), (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}}));
  // Some vertex near the centre still touches all three regions.
  bool meet = false;
  for (Vertex v : plane.vertices()) {
    if ((plane.position(v) - Vec3(0.5, 0.5, 0)).norm() > 0.04) continue;
    std::set<int> around;
    for (Face f : plane.incident_faces(v)) around.insert(r.labels[f.idx()]);
    meet = meet || around.size() == 3;
  }
  EXPECT_TRUE(meet);
}

TEST(BoundarySmoothing, AClosedLoopStaysOneRegionOfAboutItsArea) {
  const SurfaceMesh plane = make_plane({.nx = 60, .ny = 60, .jitter = 0.3});
  const std::vector<int> disk = label_by(plane, [](const Vec3& c) {
    const Vec3 d = c - Vec3(0.5, 0.5, 0);
    return d.norm() < 0.25 + 0.02 * std::sin(9 * std::atan2(d.y(), d.x())) ? 1 : 0;
  });
  const BoundarySmoothingResult r = smooth_boundaries(plane, fs_embedding(plane), disk);
  EXPECT_EQ(pieces(plane, r.labels), (std::map<int, int>{{0, 1}, {1, 1}}));
  EXPECT_GT(r.faces_changed, 0u);
  EXPECT_LT(cut_length(plane, r.labels), cut_length(plane, disk));
  EXPECT_NEAR(double(count(r.labels, 1)), double(count(disk, 1)), 0.15 * double(count(disk, 1)));
}

TEST(BoundarySmoothing, SmallerPiecesOfARegionJoinTheirNeighbour) {
  const SurfaceMesh plane = make_plane({.nx = 30, .ny = 30});
  // Left and right halves, with one stray face of the right's label on the left's border (its
  // boundary, two edges from border to border, has no shorter path to take).
  std::vector<int> labels = label_by(plane, [](const Vec3& c) { return c.x() > 0.5 ? 1 : 0; });
  Face stray;
  for (Face f : plane.faces()) {
    const Vec3 c = face_centroid(plane, f);
    if (c.x() > 0.18 && c.x() < 0.22 && c.y() < 0.02 && !stray.is_valid()) stray = f;
  }
  ASSERT_TRUE(stray.is_valid());
  labels[stray.idx()] = 1;
  ASSERT_EQ(pieces(plane, labels), (std::map<int, int>{{0, 1}, {1, 2}}));
  const BoundarySmoothingResult r = smooth_boundaries(plane, fs_embedding(plane), labels);
  EXPECT_EQ(pieces(plane, r.labels), (std::map<int, int>{{0, 1}, {1, 1}}));
  EXPECT_EQ(r.island_faces, 1u);
  EXPECT_EQ(r.labels[stray.idx()], 0);
}

TEST(BoundarySmoothing, ZeroRoundsChangeNothingAndBadInputIsRefused) {
  const SurfaceMesh plane = make_plane({.nx = 8, .ny = 8});
  const std::vector<int> labels =
      label_by(plane, [](const Vec3& c) { return c.x() < 0.5 ? 0 : 1; });
  const FsEmbedding e = fs_embedding(plane);
  EXPECT_EQ(smooth_boundaries(plane, e, labels, {.rounds = 0}).labels, labels);
  EXPECT_THROW(smooth_boundaries(plane, e, std::vector<int>(3, 0)), InvalidInput);
  EXPECT_THROW(smooth_boundaries(plane, e, labels, {.band_rings = 0}), InvalidInput);
  EXPECT_THROW(smooth_boundaries(plane, e, labels, {.rounds = -1}), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
