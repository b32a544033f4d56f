#include "reliefseg/relief/feature_kappa_table.h"

#include "reliefseg/learn/cross_validation.h"
#include "training_samples.h"

namespace reliefseg {

FeatureKappaTable feature_kappa_table(const SurfaceMesh& mesh, const SpotVertices& spots,
                                      const ClassificationOptions& options) {
  const detail::TrainingSamples samples = detail::training_samples(spots, options);
  TextureFeatureOptions texture = options.texture;
  texture.features = {};
  const FeatureMatrix f = texture_features(mesh, texture, samples.vertices);
  detail::check_not_constant(f.values, f.features);
  const detail::SearchSample sample = detail::search_sample(f.values, samples.labels, options);

  FeatureKappaTable table;
  table.radius = f.radius;
  table.relief_samples = samples.relief;
  table.background_samples = samples.background;
  table.search_samples = sample.labels.size();
  std::vector<SvmCandidate> singles;
  for (Eigen::Index j = 0; j < sample.x.cols(); ++j) singles.push_back({{j}, {}});
  table.cv_kappa = cross_validated_kappas(sample.x, sample.labels, sample.folds, singles);
  for (const ConfusionMatrix& confusion : training_confusions(sample.x, sample.labels, singles)) {
    table.training_kappa.push_back(cohen_kappa(confusion));
  }
  return table;
}

}  // namespace reliefseg
