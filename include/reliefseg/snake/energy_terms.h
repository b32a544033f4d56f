#pragma once

#include <span>
#include <vector>

#include "reliefseg/core/closest_point.h"
#include "reliefseg/snake/snake_curve.h"

namespace reliefseg {

/// Weights of a snake's internal terms, tension E_t and bending E_b, and of its deflation E_d
/// (paper 000 §4.3; the terms below).
struct SnakeWeights {
  double tension = 1;
  double bending = 0.3;
  double deflation = 1;
};

/// Where a snaxel stands: the unit surface normal (interpolated vertex normals) and the unit
/// direction across the curve, in the tangent plane, towards the side the snake moves into;
/// zero where the curve has no tangent.
struct SnaxelFrame {
  Vec3 normal = Vec3::Zero();
  Vec3 inward = Vec3::Zero();
};

/// What an energy term sees of the snake around the snaxel being moved.
struct SnaxelContext {
  const SnakeCurve& curve;
  std::size_t index;
  Vec3 normal;            ///< unit surface normal at the snaxel
  Vec3 inward;            ///< unit direction in the tangent plane, across the curve, to the side
                          ///< the snake moves into
  double segment_length;  ///< the phase's target segment length
  std::span<const ClosestPoint> candidates;  ///< the positions about to be assessed, the
                                             ///< snaxel's own among them
};

/// One term of the snake energy (paper 000 §4.3): the energy of moving a snaxel to a candidate
/// position. Energies are dimensionless (lengths in segment lengths) so that the weights alone
/// balance the terms.
class EnergyTerm {
 public:
  explicit EnergyTerm(double weight) : weight_(weight) {}
  virtual ~EnergyTerm() = default;
  /// Called once per pass over the curve, before its snaxels are visited, with each snaxel's
  /// frame as the curve stands: what a term may prepare for all snaxels at once. A snaxel has
  /// not moved when it is visited, but its frame has if a neighbour has.
  virtual void begin_pass(const SnakeCurve&, std::span<const SnaxelFrame>) {}
  /// Called once per snaxel visit, before its candidates are assessed.
  virtual void begin_snaxel(const SnaxelContext&) {}
  virtual double energy(const SnaxelContext& at, const ClosestPoint& candidate) const = 0;
  double weight() const { return weight_; }

 private:
  double weight_;
};

/// Internal tension E_t: squared relative deviation of both adjacent segments from the target
/// length, sum ((|c - p_j| - L) / L)^2.
class TensionEnergy : public EnergyTerm {
 public:
  using EnergyTerm::EnergyTerm;
  double energy(const SnaxelContext& at, const ClosestPoint& candidate) const override;
};

/// Internal bending E_b: squared discrete curvature |p_prev - 2 c + p_next|^2 / L^2.
class BendingEnergy : public EnergyTerm {
 public:
  using EnergyTerm::EnergyTerm;
  double energy(const SnaxelContext& at, const ClosestPoint& candidate) const override;
};

/// Deflation E_d: minus the displacement towards the inward side, in segment lengths, a pull
/// that drives the snake on where the feature energy is flat. Given the internal terms, its
/// strength is balanced dynamically against them (the authors' smooth-background snake, paper
/// 000 §2.5): for each snaxel it is raised by the largest rise of the weighted internal energy
/// per unit of inward displacement among the snaxel's candidates, up to half its weight, so that
/// the internal terms hold the curve back less where it must bend into a concavity; otherwise
/// the weight alone sets the pull against them.
/// \throw InvalidInput if balanced with a weight that is not positive.
class DeflationEnergy : public EnergyTerm {
 public:
  explicit DeflationEnergy(double weight, std::vector<const EnergyTerm*> balanced_against = {});
  void begin_snaxel(const SnaxelContext& at) override;
  double energy(const SnaxelContext& at, const ClosestPoint& candidate) const override;

 private:
  std::vector<const EnergyTerm*> internal_;
  double boost_ = 0;  // the balancing rise, in units of the weight
};

/// A feature energy given per vertex and interpolated linearly inside faces: E_f^c = 0.5 Label
/// (eq. 14, Label = +1 relief, -1 background) or E_f^o = -sign(P) P^2 (eq. 15). Holds a
/// reference to the field and the mesh.
class FieldEnergy : public EnergyTerm {
 public:
  FieldEnergy(double weight, const SurfaceMesh& mesh, const VertexData<double>& field)
      : EnergyTerm(weight), mesh_(mesh), field_(field) {}
  double energy(const SnaxelContext& at, const ClosestPoint& candidate) const override;

 private:
  const SurfaceMesh& mesh_;
  const VertexData<double>& field_;
};

/// Attraction E_a (paper 000 eq. 16): q is the point of greatest planarity P within distance
/// `reach` across the curve (sampled every `spacing` along the snaxel's inward direction, both
/// ways, each sample's closest surface point found by a local search from the previous one's,
/// ClosestPointQuery::closest_near); every candidate on q's side of the snaxel gets
/// -(P(snaxel) - P(q))^2, the others
/// 0, so snaxels are pulled towards q while it is markedly more planar-peaked than where they
/// are. P is a per-vertex field (here the normalised integral planarity), interpolated in faces.
/// The samples of every snaxel are found at the start of each pass, in parallel, and again
/// for a snaxel whose frame has changed by its visit.
class AttractionEnergy : public EnergyTerm {
 public:
  AttractionEnergy(double weight, const SurfaceMesh& mesh, const ClosestPointQuery& surface,
                   const VertexData<double>& planarity, double reach, double spacing)
      : EnergyTerm(weight),
        mesh_(mesh),
        surface_(surface),
        planarity_(planarity),
        reach_(reach),
        spacing_(spacing) {}
  void begin_pass(const SnakeCurve& curve, std::span<const SnaxelFrame> frames) override;
  void begin_snaxel(const SnaxelContext& at) override;
  double energy(const SnaxelContext& at, const ClosestPoint& candidate) const override;

 private:
  const SurfaceMesh& mesh_;
  const ClosestPointQuery& surface_;
  const VertexData<double>& planarity_;
  double reach_, spacing_;
  struct Pull {
    Vec3 inward = Vec3::Zero();   // the direction sampled
    Vec3 towards = Vec3::Zero();  // from the snaxel to q; zero when q is the snaxel
    double strength = 0;          // (P(snaxel) - P(q))^2
  };
  Pull pull(const SnakeCurve& curve, std::size_t i, const Vec3& inward) const;
  std::vector<Pull> pulls_;  // per snaxel
};

/// The per-vertex field of eq. 14 from 0/1 classification labels: 0.5 for relief, -0.5 for
/// background. \throw InvalidInput if there is not one 0/1 label per vertex.
VertexData<double> classification_energy(const SurfaceMesh& mesh, std::span<const int> labels);

}  // namespace reliefseg
