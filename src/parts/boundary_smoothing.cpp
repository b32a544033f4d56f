#include "reliefseg/parts/boundary_smoothing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <vector>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/topology.h"

namespace reliefseg {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A boundary between regions a and b from one fixed vertex to another.
struct Piece {
  std::vector<Vertex> vertices;
  int a = 0, b = 0;
};

class Smoother {
 public:
  Smoother(const SurfaceMesh& mesh, const FsEmbedding& embedding, std::vector<int>& labels,
           const BoundarySmoothingOptions& options)
      : mesh_(mesh),
        points_(embedding.points),
        labels_(labels),
        options_(options),
        cost_(mesh.n_halfedges(), kInf),
        back_(mesh.n_halfedges(), Halfedge()),
        vertex_mark_(mesh.n_vertices(), 0),
        face_mark_(mesh.n_faces(), 0),
        cut_(mesh.n_edges(), 0),
        own_(mesh.n_edges(), 0) {
    double sum = 0;
    for (const Edge e : mesh.edges()) sum += length(mesh.halfedge(e, 0));
    mean_length_ = mesh.n_edges() > 0 ? sum / double(mesh.n_edges()) : 0;
  }

  /// One pass over every boundary piece; returns the pieces found.
  std::size_t round(std::size_t& branching) {
    const std::vector<Piece> pieces = trace(branching);
    for (const Piece& piece : pieces) smooth(piece);
    return pieces.size();
  }
  std::size_t changed() const { return changed_; }

 private:
  double length(Halfedge h) const {
    return (points_[mesh_.to_vertex(h)] - points_[mesh_.from_vertex(h)]).norm();
  }
  bool is_cut(Edge e) const {
    const Face f = mesh_.face(mesh_.halfedge(e, 0)), g = mesh_.face(mesh_.halfedge(e, 1));
    return f.is_valid() && g.is_valid() && labels_[f.idx()] != labels_[g.idx()];
  }

  /// The boundary halfedge after h (region face(h) on its left): round to_vertex(h) through
  /// the fan of faces of face(h)'s region from face(h), the first edge with another region, or
  /// the mesh's border, across it. Where a region touches itself at a vertex (two of its fans
  /// meet there, as mapping to a finer mesh leaves them), this stays on the fan it came along.
  Halfedge next_on_boundary(Halfedge h) const {
    const int region = labels_[mesh_.face(h).idx()];
    Halfedge o = mesh_.next(h);
    for (;;) {
      const Face g = mesh_.face(mesh_.opposite(o));
      if (!g.is_valid() || labels_[g.idx()] != region) return o;
      o = mesh_.next(mesh_.opposite(o));
    }
  }

  /// Pieces of boundary between fixed vertices (three or more regions, or the mesh's border);
  /// closed loops without one are split in two. A vertex where a region touches itself is not
  /// fixed: on a scan finer than the finest FS level the mapped boundaries touch themselves
  /// every few vertices, and pieces that short would neither move nor be cheap (each walks a
  /// band of band_rings rings).
  std::vector<Piece> trace(std::size_t& branching) {
    VertexData<char> fixed(mesh_.n_vertices(), 0), on_cut(mesh_.n_vertices(), 0);
    for (const Edge e : mesh_.edges()) {
      if (!is_cut(e)) continue;
      const Halfedge h = mesh_.halfedge(e, 0);
      on_cut[mesh_.from_vertex(h)] = on_cut[mesh_.to_vertex(h)] = 1;
    }
    branching = 0;
    for (const Vertex v : mesh_.vertices()) {
      if (!on_cut[v]) continue;
      std::vector<int> seen;
      for (const Face f : mesh_.incident_faces(v)) {
        if (std::find(seen.begin(), seen.end(), labels_[f.idx()]) == seen.end()) {
          seen.push_back(labels_[f.idx()]);
        }
      }
      fixed[v] = seen.size() >= 3 || mesh_.is_boundary(v);
      branching += fixed[v];
    }
    EdgeData<char> done(mesh_.n_edges(), 0);
    std::vector<Piece> pieces;
    const auto walk = [&](Halfedge h) {
      Piece piece;
      const Face f = mesh_.face(h), g = mesh_.face(mesh_.opposite(h));
      piece.a = labels_[f.idx()], piece.b = labels_[g.idx()];
      piece.vertices.push_back(mesh_.from_vertex(h));
      for (;;) {
        done[mesh_.edge(h)] = 1;
        const Vertex v = mesh_.to_vertex(h);
        piece.vertices.push_back(v);
        if (fixed[v]) break;
        const Halfedge next = next_on_boundary(h);
        if (done[mesh_.edge(next)] || !is_cut(mesh_.edge(next))) break;  // the loop closed
        h = next;
      }
      return piece;
    };
    for (const Vertex v : mesh_.vertices()) {
      if (!fixed[v]) continue;
      for (const Halfedge h : mesh_.outgoing_halfedges(v)) {
        if (!done[mesh_.edge(h)] && is_cut(mesh_.edge(h))) pieces.push_back(walk(h));
      }
    }
    for (const Edge e : mesh_.edges()) {
      if (done[e] || !is_cut(e)) continue;
      Piece loop = walk(mesh_.halfedge(e, 0));
      const std::size_t half = loop.vertices.size() / 2;
      if (loop.vertices.front() != loop.vertices.back() || half < 2) continue;
      Piece second{
          {loop.vertices.begin() + std::ptrdiff_t(half), loop.vertices.end()}, loop.a, loop.b};
      loop.vertices.resize(half + 1);
      pieces.push_back(std::move(loop));
      pieces.push_back(std::move(second));
    }
    return pieces;
  }

  void smooth(const Piece& piece) {
    if (piece.vertices.size() < 3) return;  // nothing between the fixed ends
    mark_ += 2;  // fresh marks: vertices reached / interior, faces in the band / visited
    band(piece);
    const std::vector<Edge> path = shortest_path(piece.vertices.front(), piece.vertices.back());
    if (path.empty()) return;
    relabel(path, piece);
  }

  /// Marks the band: vertices within band_rings rings of the piece, or as many as it has
  /// vertices if fewer (vertex mark mark_), the faces of a or b with all corners there (face
  /// mark mark_), and the interior vertices, all of whose faces are band faces (vertex mark
  /// mark_ + 1).
  void band(const Piece& piece) {
    band_faces_.clear();
    std::vector<Vertex> ring(piece.vertices);
    for (const Vertex v : ring) vertex_mark_[v] = mark_;
    std::vector<Vertex> reached = ring;
    // A piece moves no farther than its own length; the short ones between fixed vertices
    // close together (the fringe where three mapped boundaries meet on a fine scan: 840
    // branching vertices, 2,335 pieces on the 4M bird) would each walk the whole band.
    const int rings = std::min(options_.band_rings, int(piece.vertices.size()));
    for (int r = 0; r < rings; ++r) {
      std::vector<Vertex> next;
      for (const Vertex v : ring) {
        for (const Halfedge h : mesh_.outgoing_halfedges(v)) {
          const Vertex u = mesh_.to_vertex(h);
          if (vertex_mark_[u] == mark_) continue;
          vertex_mark_[u] = mark_;
          next.push_back(u);
        }
      }
      reached.insert(reached.end(), next.begin(), next.end());
      ring = std::move(next);
    }
    for (const Vertex v : reached) {
      for (const Halfedge h : mesh_.outgoing_halfedges(v)) {
        const Face f = mesh_.face(h);
        if (!f.is_valid() || face_mark_[f] == mark_) continue;
        const int l = labels_[f.idx()];
        const auto corners = mesh_.face_vertices(f);
        if ((l == piece.a || l == piece.b) &&
            std::all_of(corners.begin(), corners.end(),
                        [&](Vertex u) { return vertex_mark_[u] == mark_; })) {
          face_mark_[f] = mark_;
          band_faces_.push_back(f);
        }
      }
    }
    // Only face marks are read here, so marking interior vertices as they are found is safe.
    for (const Vertex v : reached) {
      if (mesh_.is_boundary(v)) continue;
      bool inside = true;
      for (const Halfedge h : mesh_.outgoing_halfedges(v))
        inside = inside && in_band(mesh_.face(h));
      if (inside) vertex_mark_[v] = mark_ + 1;
    }
  }

  bool in_band(Face f) const { return f.is_valid() && face_mark_[f] == mark_; }

  /// The spline-in-tension path from p to q (Dijkstra over directed edges, so the bending term
  /// between consecutive edges is exact); empty if there is none.
  std::vector<Edge> shortest_path(Vertex p, Vertex q) {
    const double beta = options_.bending_weight * mean_length_ * mean_length_;
    const auto usable = [&](Halfedge h) {
      const Vertex to = mesh_.to_vertex(h);
      if (to != q && vertex_mark_[to] != mark_ + 1) return false;
      return in_band(mesh_.face(h)) && in_band(mesh_.face(mesh_.opposite(h)));
    };
    const auto direction = [&](Halfedge h) {
      const Vec6 d = points_[mesh_.to_vertex(h)] - points_[mesh_.from_vertex(h)];
      const double n = d.norm();
      return n > 0 ? Vec6(d / n) : Vec6(Vec6::Zero());
    };
    using Item = std::pair<double, Index>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    touched_.clear();
    for (const Halfedge h : mesh_.outgoing_halfedges(p)) {
      if (!usable(h)) continue;
      cost_[h] = length(h);
      back_[h] = Halfedge();
      touched_.push_back(h);
      heap.push({cost_[h], h.idx()});
    }
    Halfedge end;
    while (!heap.empty()) {
      const auto [c, i] = heap.top();
      heap.pop();
      const Halfedge h(i);
      if (c > cost_[h]) continue;
      const Vertex v = mesh_.to_vertex(h);
      if (v == q) {
        end = h;
        break;
      }
      const Vec6 t = direction(h);
      const double l = length(h);
      for (const Halfedge o : mesh_.outgoing_halfedges(v)) {
        if (mesh_.to_vertex(o) == mesh_.from_vertex(h) || !usable(o)) continue;
        const double lo = length(o);
        const double bend = l + lo > 0 ? (direction(o) - t).squaredNorm() / (0.5 * (l + lo)) : 0;
        const double nc = c + lo + beta * bend;
        if (nc < cost_[o]) {
          if (std::isinf(cost_[o])) touched_.push_back(o);
          cost_[o] = nc;
          back_[o] = h;
          heap.push({nc, o.idx()});
        }
      }
    }
    std::vector<Edge> path;
    for (Halfedge h = end; h.is_valid(); h = back_[h]) path.push_back(mesh_.edge(h));
    for (const Halfedge h : touched_) cost_[h] = kInf;
    return path;
  }

  /// The band's faces take the region of the side of the path they lie on. The other pieces'
  /// boundaries are walls too (a closed loop's other half, say); the piece's own old edges are
  /// not.
  void relabel(const std::vector<Edge>& path, const Piece& piece) {
    const int a = piece.a, b = piece.b;
    const auto own = [&](char value) {
      for (std::size_t i = 0; i + 1 < piece.vertices.size(); ++i) {
        own_[mesh_.edge(mesh_.find_halfedge(piece.vertices[i], piece.vertices[i + 1]))] = value;
      }
    };
    own(1);
    for (const Edge e : path) cut_[e] = 1;
    std::vector<std::pair<Face, int>> changes;  // (face, new label), decided before any change
    std::vector<Face> component, stack;
    for (const Face start : band_faces_) {
      if (face_mark_[start] != mark_) continue;  // visited
      component.clear();
      stack.assign({start});
      face_mark_[start] = mark_ + 1;
      bool touches_a = false, touches_b = false;
      while (!stack.empty()) {
        const Face f = stack.back();
        stack.pop_back();
        component.push_back(f);
        Halfedge h = mesh_.halfedge(f);
        for (int i = 0; i < 3; ++i, h = mesh_.next(h)) {
          const Edge e = mesh_.edge(h);
          if (cut_[e] || (!own_[e] && is_cut(e))) continue;
          const Face g = mesh_.face(mesh_.opposite(h));
          if (!g.is_valid()) continue;
          if (face_mark_[g] == mark_) {
            face_mark_[g] = mark_ + 1;
            stack.push_back(g);
          } else if (face_mark_[g] != mark_ + 1) {
            touches_a = touches_a || labels_[g.idx()] == a;
            touches_b = touches_b || labels_[g.idx()] == b;
          }
        }
      }
      if (touches_a == touches_b) continue;
      for (const Face f : component) {
        if (labels_[f.idx()] != (touches_a ? a : b)) changes.push_back({f, touches_a ? a : b});
      }
    }
    for (const Edge e : path) cut_[e] = 0;
    own(0);
    for (const auto& [f, label] : changes) labels_[f.idx()] = label;
    changed_ += changes.size();
  }

  const SurfaceMesh& mesh_;
  const VertexData<Vec6>& points_;
  std::vector<int>& labels_;
  const BoundarySmoothingOptions& options_;
  double mean_length_ = 0;
  HalfedgeData<double> cost_;
  HalfedgeData<Halfedge> back_;
  std::vector<Halfedge> touched_;
  VertexData<unsigned> vertex_mark_;
  FaceData<unsigned> face_mark_;
  unsigned mark_ = 0;
  std::size_t changed_ = 0;
  EdgeData<char> cut_, own_;
  std::vector<Face> band_faces_;
};

/// Leaves every region in one piece: each smaller piece of a region joins the neighbouring region
/// it shares most edges with (islands a relabelled band may leave, or the mapping to the input).
/// Returns the faces moved.
std::size_t merge_islands(const SurfaceMesh& mesh, std::vector<int>& labels) {
  const FaceRegions pieces = label_face_regions(mesh, labels);
  const FaceData<Index>& piece = pieces.face_region;
  std::vector<std::size_t> size(pieces.count, 0);
  std::vector<int> label_of(pieces.count);
  for (const Face f : mesh.faces()) ++size[piece[f]], label_of[piece[f]] = labels[f.idx()];
  std::map<int, Index> largest;
  for (Index id = 0; id < Index(size.size()); ++id) {
    const auto [it, fresh] = largest.try_emplace(label_of[id], id);
    if (!fresh && size[id] > size[it->second]) it->second = id;
  }
  // Smallest pieces first, each into the region it borders most (as it stands by then).
  std::vector<Index> islands;
  for (Index id = 0; id < Index(size.size()); ++id) {
    if (largest[label_of[id]] != id) islands.push_back(id);
  }
  std::sort(islands.begin(), islands.end(), [&](Index x, Index y) { return size[x] < size[y]; });
  std::vector<std::vector<Face>> faces(size.size());
  for (const Face f : mesh.faces()) {
    if (largest[label_of[piece[f]]] != piece[f]) faces[piece[f]].push_back(f);
  }
  std::size_t moved = 0;
  for (const Index id : islands) {
    std::map<int, std::size_t> border;
    for (const Face f : faces[id]) {
      for (const Face g : mesh.face_neighbours(f)) {
        if (g.is_valid() && labels[g.idx()] != label_of[id]) ++border[labels[g.idx()]];
      }
    }
    if (border.empty()) continue;  // a whole component of the mesh
    const int into =
        std::max_element(border.begin(), border.end(), [](const auto& x, const auto& y) {
          return x.second < y.second;
        })->first;
    for (const Face f : faces[id]) labels[f.idx()] = into;
    moved += faces[id].size();
  }
  return moved;
}

}  // namespace

BoundarySmoothingResult smooth_boundaries(const SurfaceMesh& mesh, const FsEmbedding& embedding,
                                          std::span<const int> labels,
                                          const BoundarySmoothingOptions& options) {
  if (labels.size() != mesh.n_faces()) {
    throw InvalidInput("boundary smoothing: labels must be one per face");
  }
  if (options.rounds < 0 || options.band_rings < 1 || !(options.bending_weight >= 0)) {
    throw InvalidInput(
        "boundary smoothing: rounds and the bending weight must be >= 0, band rings >= 1");
  }
  BoundarySmoothingResult result;
  result.labels.assign(labels.begin(), labels.end());
  Smoother smoother(mesh, embedding, result.labels, options);
  for (int r = 0; r < options.rounds; ++r) {
    result.segments = smoother.round(result.branching_vertices);
  }
  result.faces_changed = smoother.changed();
  if (options.rounds > 0) result.island_faces = merge_islands(mesh, result.labels);
  return result;
}

}  // namespace reliefseg
