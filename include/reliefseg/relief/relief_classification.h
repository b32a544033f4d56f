#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "reliefseg/core/annotations.h"
#include "reliefseg/learn/confusion_matrix.h"
#include "reliefseg/learn/feature_selection.h"
#include "reliefseg/learn/svm_classifier.h"
#include "reliefseg/relief/texture_period.h"
#include "reliefseg/texture/texture_feature_cache.h"
#include "reliefseg/texture/texture_features.h"

namespace reliefseg {

/// Which features the classifier uses (paper 000 §4.2.2, §5).
enum class FeatureStrategy {
  All,    ///< the 81 features
  Sffs,   ///< sequential floating forward search with the cross-validated kappa
  Kappa,  ///< every feature whose single-feature kappa exceeds the threshold
};

enum class SvmTuning {
  Defaults,    ///< C = 1, gamma = 1 / #features (LIBSVM's defaults, the paper's choice)
  GridSearch,  ///< (C, gamma) by cross-validated kappa (learn/svm_grid_search.h)
};

/// What becomes of the classification's connected regions.
enum class RegionFilter {
  None,    ///< the SVM's label at every vertex
  Marked,  ///< only relief regions holding a relief spot (relief/marked_regions.h)
};

/// Fewest vertices a class's spots must cover.
inline constexpr std::size_t kMinClassVertices = 10;

struct ClassificationOptions {
  /// Radius, bins and balls of the features (radius 0: kDefaultRadiusEdges mean edge lengths
  /// of the parts of the mesh the spots lie on); the classifier chooses features and vertices.
  TextureFeatureOptions texture;
  FeatureStrategy strategy = FeatureStrategy::Sffs;
  SvmTuning tuning = SvmTuning::Defaults;
  RegionFilter regions = RegionFilter::Marked;
  /// RegionFilter::Marked also keeps the relief regions within this many r of a kept one
  /// (relief/marked_regions.h): a thin part that the classifier's boundary band cuts off at its
  /// root (an arm at the shoulder) lies within r / 2 of the rest.
  double region_gap = 0.5;
  int folds = 3;  ///< k of the k-fold cross-validations
  /// The stratified sample of training vertices (at most this many) on which features are
  /// assessed: SFFS, the single-feature kappas and the grid search. LIBSVM's training time
  /// grows with the square of the samples; 1500 keeps an SFFS step near a second.
  std::size_t search_samples = 1500;
  /// The stratified sample of the spots' vertices (at most this many) the final SVM is trained
  /// on and the features are computed at: the spots of a scan at 1M vertices cover 90k
  /// vertices, whose SVM training alone, quadratic in the samples, took minutes. 10,000 is
  /// above every spot set of the catalogue at 60k vertices and of held-out random seeds
  /// 10001-10040 at 57k (at most 9,381).
  std::size_t max_training_samples = 10000;
  double kappa_threshold = 0.75;  ///< FeatureStrategy::Kappa: 'excellent' (paper 000 §5)
  std::uint64_t seed = 1;         ///< the sample and the folds
  std::function<void(std::string_view stage)> progress;  ///< called as each stage starts
  /// Where set, and a cache of the mesh classified, the features are taken from and kept in it
  /// (a second classification of the mesh computes only what the first did not).
  TextureFeatureCache* feature_cache = nullptr;
};

/// Seconds per stage.
struct ClassificationTimings {
  double training_features = 0;  ///< the candidate features at the training vertices
  double selection = 0;          ///< feature selection and parameter search
  double training = 0;           ///< the final SVM and its cross-validation
  double mesh_features = 0;      ///< the selected features at every vertex
  double prediction = 0;
};

struct ReliefClassification {
  std::vector<int> labels;          ///< per vertex: 1 = relief, 0 = background (filtered)
  Eigen::VectorXd decision_values;  ///< per vertex: the SVM's, positive for relief
  std::vector<FeatureId> features;  ///< the selected features
  /// SFFS moves (columns are feature ids); empty for the other strategies.
  std::vector<SelectionStep> selection_trace;
  /// FeatureStrategy::Kappa: the single-feature kappa of every feature, by id.
  std::vector<double> feature_kappas;
  SvmParameters svm;  ///< gamma resolved
  int support_vectors = 0;
  double radius = 0;  ///< the r of the features
  /// Estimated on the background spots, for the reports to say when r is far below it; the
  /// default r does not follow it (docs/classification.md says why).
  TexturePeriod texture_period;
  std::size_t spot_vertices = 0;  ///< the spots' vertices; relief + background samples train
  std::size_t relief_samples = 0, background_samples = 0, search_samples = 0;
  ConfusionMatrix training_confusion;  ///< the final SVM on its own training vertices
  double training_kappa = 0;           ///< optimistic: what paper 000 reports
  ConfusionMatrix cv_confusion;        ///< k-fold over every training vertex
  double cv_kappa = 0;
  /// Training vertices whose class by the SVM differs from their spot's (paper 000 §4.2.1
  /// step 5: candidates for mislabelled training data); before the region filter.
  std::vector<Vertex> outliers;
  ClassificationTimings seconds;
};

/// Classifies every vertex as relief or background (paper 000 §4.2): texture features at the
/// spots' vertices (a stratified sample of at most max_training_samples), feature selection,
/// an RBF SVM trained on them, and only the selected features computed on the whole mesh,
/// then the region filter.
/// \throw InvalidInput if a class covers fewer than kMinClassVertices vertices, a vertex lies
///        in spots of both classes, or a feature is constant over the training vertices (each
///        message says which), or a negative or non-finite region gap; as texture_features
///        for the texture options.
ReliefClassification classify_relief(const SurfaceMesh& mesh, const SpotVertices& spots,
                                     const ClassificationOptions& options = {});

}  // namespace reliefseg
