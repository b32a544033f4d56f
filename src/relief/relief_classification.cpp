#include "reliefseg/relief/relief_classification.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <span>

#include "relief_detail.h"
#include "reliefseg/core/errors.h"
#include "reliefseg/learn/cross_validation.h"
#include "reliefseg/learn/svm_grid_search.h"
#include "reliefseg/relief/marked_regions.h"
#include "reliefseg/relief/texture_period.h"
#include "training_samples.h"

namespace reliefseg {

namespace {

class ReliefClassifier {
 public:
  ReliefClassifier(const SurfaceMesh& mesh, const SpotVertices& spots,
                   const ClassificationOptions& options)
      : mesh_(mesh),
        spots_(spots),
        options_(options),
        samples_(detail::training_samples(spots, options)) {
    result_.spot_vertices = samples_.spot_vertices;
    result_.relief_samples = samples_.relief;
    result_.background_samples = samples_.background;
  }

  ReliefClassification run() {
    Eigen::MatrixXd mesh_x = candidate_features();
    select_features();
    const SvmClassifier svm = train();
    if (options_.strategy == FeatureStrategy::All) {
      stage("classifying every vertex");
    } else {
      stage("computing the selected features at every vertex");
      const auto start = detail::Clock::now();
      mesh_x = features(result_.features).values;
      result_.seconds.mesh_features = detail::seconds_since(start);
      stage("classifying every vertex");
    }
    predict(svm, mesh_x);
    return std::move(result_);
  }

 private:
  void stage(std::string_view name) const {
    if (options_.progress) options_.progress(name);
  }

  /// `ids` (empty = every feature) at `vertices`, or at every vertex.
  FeatureMatrix features(std::vector<FeatureId> ids,
                         std::optional<std::span<const Vertex>> vertices = std::nullopt) {
    TextureFeatureOptions texture = options_.texture;
    texture.features = std::move(ids);
    TextureFeatureCache* cache = options_.feature_cache;
    if (cache && &cache->mesh() != &mesh_) cache = nullptr;  // a proxy's classification
    FeatureMatrix f =
        cache      ? (vertices ? cache->features(texture, *vertices) : cache->features(texture))
        : vertices ? texture_features(mesh_, texture, *vertices)
                   : texture_features(mesh_, texture);
    result_.radius = f.radius;
    return f;
  }

  /// The 81 features at the training vertices (into x_); with FeatureStrategy::All they are
  /// computed at every vertex at once and returned for the prediction.
  Eigen::MatrixXd candidate_features() {
    const auto start = detail::Clock::now();
    Eigen::MatrixXd mesh_x;
    if (options_.strategy == FeatureStrategy::All) {
      stage("computing the 81 features at every vertex");
      mesh_x = features({}).values;
      std::vector<Eigen::Index> rows;
      for (Vertex v : samples_.vertices) rows.push_back(Eigen::Index(v.idx()));
      x_ = mesh_x(rows, Eigen::all);
    } else {
      stage("computing the 81 features at the training vertices");
      x_ = features({}, samples_.vertices).values;
    }
    detail::check_not_constant(x_, all_features());
    result_.seconds.training_features = detail::seconds_since(start);
    return mesh_x;
  }

  void select_features() {
    stage("selecting features");
    const auto start = detail::Clock::now();
    const detail::SearchSample sample = detail::search_sample(x_, samples_.labels, options_);
    result_.search_samples = sample.labels.size();
    std::vector<Eigen::Index> columns;
    switch (options_.strategy) {
      case FeatureStrategy::All:
        for (Eigen::Index j = 0; j < x_.cols(); ++j) columns.push_back(j);
        break;
      case FeatureStrategy::Sffs: {
        FeatureSubset subset = sffs(sample.x, sample.labels, sample.folds);
        columns = std::move(subset.columns);
        result_.selection_trace = std::move(subset.trace);
        break;
      }
      case FeatureStrategy::Kappa:
        result_.feature_kappas = single_feature_kappas(sample.x, sample.labels, sample.folds);
        columns = above_threshold(result_.feature_kappas);
        break;
    }
    for (Eigen::Index j : columns) result_.features.push_back(FeatureId::from_index(int(j)));
    x_ = Eigen::MatrixXd(x_(Eigen::all, columns));
    if (options_.tuning == SvmTuning::GridSearch) {
      result_.svm = grid_search_svm(sample.x(Eigen::all, columns), sample.labels, sample.folds)
                        .best.parameters;
    }
    result_.seconds.selection = detail::seconds_since(start);
  }

  /// The features above the kappa threshold, or the best one if none is.
  std::vector<Eigen::Index> above_threshold(const std::vector<double>& kappas) const {
    std::vector<Eigen::Index> columns;
    Eigen::Index best = 0;
    for (Eigen::Index j = 0; j < Eigen::Index(kappas.size()); ++j) {
      if (kappas[std::size_t(j)] > options_.kappa_threshold) columns.push_back(j);
      if (kappas[std::size_t(j)] > kappas[std::size_t(best)]) best = j;
    }
    if (columns.empty()) columns.push_back(best);
    return columns;
  }

  SvmClassifier train() {
    stage("training the SVM");
    const auto start = detail::Clock::now();
    SvmClassifier svm = SvmClassifier::train(x_, samples_.labels, result_.svm);
    result_.svm = svm.parameters();
    result_.support_vectors = svm.support_vectors();
    std::vector<Eigen::Index> all(std::size_t(x_.cols()));
    for (Eigen::Index j = 0; j < x_.cols(); ++j) all[std::size_t(j)] = j;
    const std::vector<int> folds = stratified_folds(samples_.labels, options_.folds, options_.seed);
    result_.cv_confusion = cross_validate(x_, samples_.labels, folds,
                                          std::vector<SvmCandidate>{{all, result_.svm}})[0];
    result_.cv_kappa = cohen_kappa(result_.cv_confusion);
    result_.seconds.training = detail::seconds_since(start);
    return svm;
  }

  void predict(const SvmClassifier& svm, const Eigen::MatrixXd& mesh_x) {
    const auto start = detail::Clock::now();
    result_.decision_values = svm.decision_values(mesh_x);
    result_.labels.resize(std::size_t(mesh_x.rows()));
    for (Eigen::Index i = 0; i < mesh_x.rows(); ++i) {
      result_.labels[std::size_t(i)] = result_.decision_values(i) > 0;
    }
    for (std::size_t k = 0; k < samples_.vertices.size(); ++k) {
      const Vertex v = samples_.vertices[k];
      const bool truth = samples_.labels[k] == 1, predicted = result_.labels[v.idx()] == 1;
      result_.training_confusion.add(truth, predicted);
      if (truth != predicted) result_.outliers.push_back(v);
    }
    result_.training_kappa = cohen_kappa(result_.training_confusion);
    if (options_.regions == RegionFilter::Marked) {
      result_.labels = keep_marked_regions(mesh_, result_.labels, spots_.relief,
                                           options_.region_gap * result_.radius);
    }
    result_.seconds.prediction = detail::seconds_since(start);
  }

  const SurfaceMesh& mesh_;
  const SpotVertices& spots_;
  const ClassificationOptions& options_;
  detail::TrainingSamples samples_;
  Eigen::MatrixXd x_;  // features at the training vertices, selected columns after selection
  ReliefClassification result_;
};

}  // namespace

ReliefClassification classify_relief(const SurfaceMesh& mesh, const SpotVertices& spots,
                                     const ClassificationOptions& options) {
  if (!std::isfinite(options.region_gap) || options.region_gap < 0) {
    throw InvalidInput(
        fmt::format("the region gap ({} r) must be finite and non-negative", options.region_gap));
  }
  ClassificationOptions resolved = options;
  const TexturePeriod period = estimate_texture_period(mesh, spots.background);
  if (resolved.texture.radius == 0) {  // one r for the training and the prediction alike
    std::vector<Vertex> marked = spots.relief;
    marked.insert(marked.end(), spots.background.begin(), spots.background.end());
    resolved.texture.radius = default_texture_radius(mesh, marked);
  }
  ReliefClassification result = ReliefClassifier(mesh, spots, resolved).run();
  result.texture_period = period;
  return result;
}

}  // namespace reliefseg
