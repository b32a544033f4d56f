#include "reliefseg/snake/energy_terms.h"

#include <fmt/format.h>

#include "reliefseg/core/errors.h"

namespace reliefseg {

double TensionEnergy::energy(const SnaxelContext& at, const ClosestPoint& candidate) const {
  const SnakeCurve& curve = at.curve;
  double e = 0;
  for (std::size_t j : {curve.previous(at.index), curve.next(at.index)}) {
    if (j == at.index) continue;  // an open curve's end
    const double deviation =
        (curve.position(j) - candidate.position).norm() / at.segment_length - 1;
    e += deviation * deviation;
  }
  return e;
}

double BendingEnergy::energy(const SnaxelContext& at, const ClosestPoint& candidate) const {
  const SnakeCurve& curve = at.curve;
  const std::size_t prev = curve.previous(at.index), next = curve.next(at.index);
  if (prev == at.index || next == at.index) return 0;
  return (curve.position(prev) - 2 * candidate.position + curve.position(next)).squaredNorm() /
         (at.segment_length * at.segment_length);
}

double DeflationEnergy::energy(const SnaxelContext& at, const ClosestPoint& candidate) const {
  return -(candidate.position - at.curve.position(at.index)).dot(at.inward) / at.segment_length;
}

double FieldEnergy::energy(const SnaxelContext&, const ClosestPoint& candidate) const {
  const auto corners = mesh_.face_vertices(candidate.point.face);
  double value = 0;
  for (int k = 0; k < 3; ++k) value += candidate.point.bary[k] * field_[corners[std::size_t(k)]];
  return value;
}

VertexData<double> classification_energy(const SurfaceMesh& mesh, std::span<const int> labels) {
  if (labels.size() != mesh.n_vertices()) {
    throw InvalidInput(fmt::format("{} classification labels for a mesh of {} vertices",
                                   labels.size(), mesh.n_vertices()));
  }
  VertexData<double> field(mesh.n_vertices());
  for (Vertex v : mesh.vertices()) {
    const int label = labels[v.idx()];
    if (label != 0 && label != 1) {
      throw InvalidInput(
          fmt::format("classification label {} of vertex {} is not 0 or 1", label, v.idx()));
    }
    field[v] = label ? 0.5 : -0.5;
  }
  return field;
}

}  // namespace reliefseg
