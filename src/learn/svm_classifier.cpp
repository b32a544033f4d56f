#include "reliefseg/learn/svm_classifier.h"

#include <fmt/format.h>
#include <libsvm/svm.h>

#include <mutex>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

/// The LIBSVM model with its own copy of the support vectors (LIBSVM's trained model points
/// into the training problem, which does not outlive train()).
struct SvmClassifier::Model {
  svm_model* svm = nullptr;
  std::vector<svm_node> support_vectors;
  double sign = 1;  // LIBSVM's decision value is positive for its first label

  ~Model() { svm_free_and_destroy_model(&svm); }
};

namespace {

/// LIBSVM prints through one global hook; silence it once, before any training.
void silence_libsvm() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function([](const char*) {}); });
}

/// A scaled sample in LIBSVM's sparse layout (1-based indices, -1 terminated).
void to_nodes(const FeatureScaling& scaling, const Eigen::MatrixXd& x, Eigen::Index row,
              svm_node* nodes) {
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    nodes[j] = {int(j) + 1, scaling.scale(j, x(row, j))};
  }
  nodes[x.cols()] = {-1, 0.0};
}

void check_training_data(const Eigen::MatrixXd& x, std::span<const int> labels) {
  if (x.rows() == 0 || x.cols() == 0) throw InvalidInput("SVM training: no samples or no features");
  if (std::size_t(x.rows()) != labels.size()) {
    throw InvalidInput(
        fmt::format("SVM training: {} samples but {} labels", x.rows(), labels.size()));
  }
  if (!x.allFinite()) throw InvalidInput("SVM training: a feature value is not finite");
  bool seen[2] = {false, false};
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != 0 && labels[i] != 1) {
      throw InvalidInput(
          fmt::format("SVM training: label {} of sample {} is not 0 or 1", labels[i], i));
    }
    seen[labels[i]] = true;
  }
  if (!seen[0] || !seen[1]) throw InvalidInput("SVM training: the samples hold only one class");
}

}  // namespace

SvmClassifier::SvmClassifier(std::unique_ptr<Model> model, FeatureScaling scaling,
                             SvmParameters parameters)
    : model_(std::move(model)), scaling_(std::move(scaling)), parameters_(parameters) {}
SvmClassifier::SvmClassifier(SvmClassifier&&) noexcept = default;
SvmClassifier& SvmClassifier::operator=(SvmClassifier&&) noexcept = default;
SvmClassifier::~SvmClassifier() = default;

SvmClassifier SvmClassifier::train(const Eigen::MatrixXd& x, std::span<const int> labels,
                                   const SvmParameters& parameters) {
  check_training_data(x, labels);
  silence_libsvm();
  FeatureScaling scaling(x);
  const Eigen::Index n = x.rows(), stride = x.cols() + 1;
  std::vector<svm_node> nodes(static_cast<std::size_t>(n * stride));
  std::vector<svm_node*> rows(static_cast<std::size_t>(n));
  std::vector<double> y(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    rows[std::size_t(i)] = &nodes[std::size_t(i * stride)];
    to_nodes(scaling, x, i, rows[std::size_t(i)]);
    y[std::size_t(i)] = labels[std::size_t(i)] ? 1.0 : -1.0;
  }
  svm_problem problem{int(n), y.data(), rows.data()};

  SvmParameters used = parameters;
  if (used.gamma <= 0) used.gamma = 1.0 / double(x.cols());
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.gamma = used.gamma;
  param.C = used.c;
  param.cache_size = 64;  // MB per training; trainings may run in parallel
  param.eps = 1e-3;
  param.shrinking = 1;
  if (const char* error = svm_check_parameter(&problem, &param)) {
    throw SolverError(fmt::format("SVM training: {}", error));
  }

  auto model = std::make_unique<Model>();
  model->svm = svm_train(&problem, &param);
  const int count = model->svm->l;
  model->support_vectors.resize(std::size_t(count * stride));
  for (int k = 0; k < count; ++k) {
    svm_node* copy = &model->support_vectors[std::size_t(k * stride)];
    std::copy_n(model->svm->SV[k], stride, copy);
    model->svm->SV[k] = copy;
  }
  model->sign = model->svm->label[0] == 1 ? 1.0 : -1.0;
  return SvmClassifier(std::move(model), std::move(scaling), used);
}

Eigen::VectorXd SvmClassifier::decision_values(const Eigen::MatrixXd& x) const {
  if (x.cols() != dimension()) {
    throw InvalidInput(
        fmt::format("SVM prediction: {} features given, the model has {}", x.cols(), dimension()));
  }
  Eigen::VectorXd values(x.rows());
  detail::ParallelErrors errors;
#pragma omp parallel
  {
    std::vector<svm_node> nodes;
    errors.run([&] { nodes.resize(std::size_t(x.cols() + 1)); });
#pragma omp for schedule(static)
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      errors.run([&] {
        to_nodes(scaling_, x, i, nodes.data());
        double value = 0;
        svm_predict_values(model_->svm, nodes.data(), &value);
        values(i) = model_->sign * value;
      });
    }
  }
  errors.rethrow();
  return values;
}

std::vector<int> SvmClassifier::predict(const Eigen::MatrixXd& x) const {
  const Eigen::VectorXd values = decision_values(x);
  std::vector<int> labels(std::size_t(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) labels[std::size_t(i)] = values(i) > 0;
  return labels;
}

int SvmClassifier::support_vectors() const {
  return model_->svm->l;
}

}  // namespace reliefseg
