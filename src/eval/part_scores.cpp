#include "reliefseg/eval/part_scores.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "reliefseg/core/dijkstra.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/core/geometry.h"

namespace reliefseg {

namespace {

/// Segment ids renumbered 0..k-1 in order of first appearance.
std::vector<Index> compact(std::span<const int> ids, std::size_t& count) {
  std::map<int, Index> number;
  std::vector<Index> result(ids.size());
  for (std::size_t f = 0; f < ids.size(); ++f) {
    result[f] = number.try_emplace(ids[f], Index(number.size())).first->second;
  }
  count = number.size();
  return result;
}

/// Overlap counts of two segmentations: sizes of each segment and of each intersection.
struct Contingency {
  std::vector<double> a, b;                     // segment sizes (predicted, truth)
  std::map<std::pair<Index, Index>, double> n;  // intersection sizes
  double total = 0;
};

Contingency contingency(const std::vector<Index>& s1, std::size_t k1, const std::vector<Index>& s2,
                        std::size_t k2) {
  Contingency c{.a = std::vector<double>(k1, 0), .b = std::vector<double>(k2, 0)};
  for (std::size_t f = 0; f < s1.size(); ++f) {
    c.a[s1[f]] += 1;
    c.b[s2[f]] += 1;
    c.n[{s1[f], s2[f]}] += 1;
  }
  c.total = double(s1.size());
  return c;
}

/// Faces outside the best-overlapping segment of the other segmentation, per segment of `from`.
double directional_hamming(const Contingency& c, bool from_truth) {
  std::vector<double> best(from_truth ? c.b.size() : c.a.size(), 0.0);
  for (const auto& [ij, count] : c.n) {
    double& b = best[from_truth ? ij.second : ij.first];
    b = std::max(b, count);
  }
  double kept = 0;
  for (double b : best) kept += b;
  return 1 - kept / c.total;
}

double rand_dissimilarity(const Contingency& c) {
  auto pairs = [](double x) { return x * (x - 1) / 2; };
  const double all = pairs(c.total);
  if (all == 0) return 0;
  double s1 = 0, s2 = 0, s12 = 0;
  for (double x : c.a) s1 += pairs(x);
  for (double x : c.b) s2 += pairs(x);
  for (const auto& [ij, x] : c.n) s12 += pairs(x);
  return 1 - (all - s1 - s2 + 2 * s12) / all;
}

/// Vertices on an edge between faces of different segments.
std::vector<Vertex> cut_vertices(const SurfaceMesh& mesh, const std::vector<Index>& s) {
  std::vector<char> on_cut(mesh.n_vertices(), 0);
  for (Edge e : mesh.edges()) {
    const Face f = mesh.face(mesh.halfedge(e, 0)), g = mesh.face(mesh.halfedge(e, 1));
    if (!f.is_valid() || !g.is_valid() || s[f.idx()] == s[g.idx()]) continue;
    on_cut[mesh.to_vertex(mesh.halfedge(e, 0)).idx()] = 1;
    on_cut[mesh.from_vertex(mesh.halfedge(e, 0)).idx()] = 1;
  }
  std::vector<Vertex> cut;
  for (Vertex v : mesh.vertices()) {
    if (on_cut[v.idx()]) cut.push_back(v);
  }
  return cut;
}

/// Area-weighted mean distance of the surface to its area centroid.
double average_radius(const SurfaceMesh& mesh) {
  double area = 0;
  Vec3 centroid = Vec3::Zero();
  std::vector<std::pair<Vec3, double>> faces;
  for (Face f : mesh.faces()) {
    const Vec3 centre = face_centroid(mesh, f);
    const double w = face_area(mesh, f);
    faces.emplace_back(centre, w);
    centroid += w * centre;
    area += w;
  }
  if (!(area > 0)) return 0;
  centroid /= area;
  double sum = 0;
  for (const auto& [centre, w] : faces) sum += w * (centre - centroid).norm();
  return sum / area;
}

double cut_discrepancy(const SurfaceMesh& mesh, const std::vector<Index>& s1,
                       const std::vector<Index>& s2) {
  const std::vector<Vertex> cut1 = cut_vertices(mesh, s1), cut2 = cut_vertices(mesh, s2);
  const double radius = average_radius(mesh);
  if (cut1.empty() || cut2.empty() || !(radius > 0)) return std::nan("");
  BoundedDijkstra dijkstra(mesh);
  double sum = 0;
  std::size_t count = 0;
  for (const auto& [from, to] : {std::pair{&cut1, &cut2}, std::pair{&cut2, &cut1}}) {
    VertexData<double> distance(mesh, std::nan(""));
    for (const Reached& r : dijkstra.run(*to)) distance[r.vertex] = r.distance;
    for (Vertex v : *from) {
      if (std::isnan(distance[v])) continue;  // another component, out of reach
      sum += distance[v];
      ++count;
    }
  }
  return count ? sum / double(count) / radius : std::nan("");
}

}  // namespace

PartScores compare_segmentations(const SurfaceMesh& mesh, std::span<const int> predicted,
                                 std::span<const int> truth) {
  for (const auto& [s, name] : {std::pair{predicted, "predicted"}, std::pair{truth, "true"}}) {
    if (s.size() != mesh.n_faces()) {
      throw InvalidInput(fmt::format("the {} segmentation has {} labels for {} faces", name,
                                     s.size(), mesh.n_faces()));
    }
  }
  if (mesh.n_faces() == 0) throw InvalidInput("no faces to compare segmentations on");
  std::size_t k1 = 0, k2 = 0;
  const std::vector<Index> s1 = compact(predicted, k1), s2 = compact(truth, k2);
  const Contingency c = contingency(s1, k1, s2, k2);
  PartScores scores;
  scores.hamming_rm = directional_hamming(c, true);
  scores.hamming_rf = directional_hamming(c, false);
  scores.hamming = 0.5 * (scores.hamming_rm + scores.hamming_rf);
  scores.rand_index = rand_dissimilarity(c);
  // Local refinement errors E(S1, S2, f) and E(S2, S1, f) per face.
  double e12 = 0, e21 = 0, local = 0;
  for (std::size_t f = 0; f < s1.size(); ++f) {
    const double overlap = c.n.at({s1[f], s2[f]});
    const double a = (c.a[s1[f]] - overlap) / c.a[s1[f]], b = (c.b[s2[f]] - overlap) / c.b[s2[f]];
    e12 += a;
    e21 += b;
    local += std::min(a, b);
  }
  scores.gce = std::min(e12, e21) / c.total;
  scores.lce = local / c.total;
  scores.cut_discrepancy = cut_discrepancy(mesh, s1, s2);
  return scores;
}

PartScores average(std::span<const PartScores> scores) {
  PartScores mean;
  if (scores.empty()) return mean;
  std::size_t defined = 0;
  double cut = 0;
  for (const PartScores& s : scores) {
    mean.hamming += s.hamming;
    mean.hamming_rm += s.hamming_rm;
    mean.hamming_rf += s.hamming_rf;
    mean.rand_index += s.rand_index;
    mean.gce += s.gce;
    mean.lce += s.lce;
    if (!std::isnan(s.cut_discrepancy)) cut += s.cut_discrepancy, ++defined;
  }
  const double n = double(scores.size());
  mean.hamming /= n, mean.hamming_rm /= n, mean.hamming_rf /= n;
  mean.rand_index /= n, mean.gce /= n, mean.lce /= n;
  mean.cut_discrepancy = defined ? cut / double(defined) : std::nan("");
  return mean;
}

}  // namespace reliefseg
