#include "reliefseg/learn/cross_validation.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <random>

#include "detail/parallel.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {

namespace {

/// Sample indices of each class (0, 1), each list shuffled with `seed`.
std::array<std::vector<Eigen::Index>, 2> shuffled_classes(std::span<const int> labels,
                                                          std::uint64_t seed) {
  std::array<std::vector<Eigen::Index>, 2> classes;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != 0 && labels[i] != 1) {
      throw InvalidInput(fmt::format("label {} of sample {} is not 0 or 1", labels[i], i));
    }
    classes[std::size_t(labels[i])].push_back(Eigen::Index(i));
  }
  std::mt19937_64 random(seed);
  for (auto& members : classes) std::shuffle(members.begin(), members.end(), random);
  return classes;
}

/// Trains on the samples outside `fold` and predicts those inside.
ConfusionMatrix validate_fold(const Eigen::MatrixXd& x, std::span<const int> labels,
                              std::span<const int> folds, int fold, const SvmCandidate& candidate) {
  std::vector<Eigen::Index> train_rows, test_rows;
  for (std::size_t i = 0; i < folds.size(); ++i) {
    (folds[i] == fold ? test_rows : train_rows).push_back(Eigen::Index(i));
  }
  std::vector<int> train_labels;
  train_labels.reserve(train_rows.size());
  for (Eigen::Index i : train_rows) train_labels.push_back(labels[std::size_t(i)]);
  const Eigen::MatrixXd train_x = x(train_rows, candidate.columns);
  const SvmClassifier svm = SvmClassifier::train(train_x, train_labels, candidate.parameters);
  const std::vector<int> predicted = svm.predict(x(test_rows, candidate.columns));
  ConfusionMatrix confusion;
  for (std::size_t k = 0; k < test_rows.size(); ++k) {
    confusion.add(labels[std::size_t(test_rows[k])] == 1, predicted[k] == 1);
  }
  return confusion;
}

/// Runs job(0 .. count-1) in parallel; rethrows the first exception a job threw.
template <typename Job>
void parallel_jobs(std::ptrdiff_t count, const Job& job) {
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic)
  for (std::ptrdiff_t k = 0; k < count; ++k) errors.run([&] { job(k); });
  errors.rethrow();
}

void check_candidates(const Eigen::MatrixXd& x, std::span<const SvmCandidate> candidates) {
  for (const SvmCandidate& candidate : candidates) {
    for (Eigen::Index column : candidate.columns) {
      if (column < 0 || column >= x.cols()) {
        throw InvalidInput(fmt::format("cross-validation: no feature column {}", column));
      }
    }
  }
}

/// The number of folds, after checking the samples, labels, folds and candidates agree.
int checked_fold_count(const Eigen::MatrixXd& x, std::span<const int> labels,
                       std::span<const int> folds, std::span<const SvmCandidate> candidates) {
  if (folds.size() != labels.size() || Eigen::Index(labels.size()) != x.rows()) {
    throw InvalidInput(fmt::format("cross-validation: {} samples, {} labels, {} folds", x.rows(),
                                   labels.size(), folds.size()));
  }
  if (!folds.empty() && *std::min_element(folds.begin(), folds.end()) < 0) {
    throw InvalidInput("cross-validation: a fold number is negative");
  }
  check_candidates(x, candidates);
  return folds.empty() ? 0 : *std::max_element(folds.begin(), folds.end()) + 1;
}

}  // namespace

std::vector<int> stratified_folds(std::span<const int> labels, int folds, std::uint64_t seed) {
  if (folds < 2)
    throw InvalidInput(fmt::format("{} folds: cross-validation needs 2 or more", folds));
  const auto classes = shuffled_classes(labels, seed);
  std::vector<int> fold_of(labels.size());
  for (int c = 0; c < 2; ++c) {
    if (classes[std::size_t(c)].size() < std::size_t(folds)) {
      throw InvalidInput(fmt::format("{}-fold cross-validation: class {} has only {} samples",
                                     folds, c, classes[std::size_t(c)].size()));
    }
    for (std::size_t k = 0; k < classes[std::size_t(c)].size(); ++k) {
      fold_of[std::size_t(classes[std::size_t(c)][k])] = int(k % std::size_t(folds));
    }
  }
  return fold_of;
}

std::vector<Eigen::Index> stratified_subset(std::span<const int> labels, std::size_t max_samples,
                                            std::uint64_t seed) {
  auto classes = shuffled_classes(labels, seed);
  std::vector<Eigen::Index> subset;
  if (labels.size() <= max_samples) {
    subset.resize(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) subset[i] = Eigen::Index(i);
    return subset;
  }
  for (auto& members : classes) {
    if (members.empty()) continue;
    const double share = double(members.size()) / double(labels.size());
    const std::size_t keep = std::clamp<std::size_t>(
        std::size_t(std::lround(share * double(max_samples))), 1, members.size());
    subset.insert(subset.end(), members.begin(), members.begin() + std::ptrdiff_t(keep));
  }
  std::sort(subset.begin(), subset.end());
  return subset;
}

std::vector<ConfusionMatrix> cross_validate(const Eigen::MatrixXd& x, std::span<const int> labels,
                                            std::span<const int> folds,
                                            std::span<const SvmCandidate> candidates) {
  const int fold_count = checked_fold_count(x, labels, folds, candidates);
  const std::ptrdiff_t jobs = std::ptrdiff_t(candidates.size()) * fold_count;
  std::vector<ConfusionMatrix> per_job(static_cast<std::size_t>(jobs));
  parallel_jobs(jobs, [&](std::ptrdiff_t job) {
    per_job[std::size_t(job)] = validate_fold(x, labels, folds, int(job % fold_count),
                                              candidates[std::size_t(job / fold_count)]);
  });
  std::vector<ConfusionMatrix> confusion(candidates.size());
  for (std::ptrdiff_t job = 0; job < jobs; ++job) {
    confusion[std::size_t(job / fold_count)] += per_job[std::size_t(job)];
  }
  return confusion;
}

std::vector<ConfusionMatrix> training_confusions(const Eigen::MatrixXd& x,
                                                 std::span<const int> labels,
                                                 std::span<const SvmCandidate> candidates) {
  check_candidates(x, candidates);
  std::vector<ConfusionMatrix> confusion(candidates.size());
  parallel_jobs(std::ptrdiff_t(candidates.size()), [&](std::ptrdiff_t k) {
    const SvmCandidate& candidate = candidates[std::size_t(k)];
    const Eigen::MatrixXd columns = x(Eigen::all, candidate.columns);
    const std::vector<int> predicted =
        SvmClassifier::train(columns, labels, candidate.parameters).predict(columns);
    for (std::size_t i = 0; i < predicted.size(); ++i) {
      confusion[std::size_t(k)].add(labels[i] == 1, predicted[i] == 1);
    }
  });
  return confusion;
}

std::vector<double> cross_validated_kappas(const Eigen::MatrixXd& x, std::span<const int> labels,
                                           std::span<const int> folds,
                                           std::span<const SvmCandidate> candidates) {
  std::vector<double> kappas;
  for (const ConfusionMatrix& confusion : cross_validate(x, labels, folds, candidates)) {
    kappas.push_back(cohen_kappa(confusion));
  }
  return kappas;
}

std::vector<double> cross_validated_kappas_until_perfect(const Eigen::MatrixXd& x,
                                                         std::span<const int> labels,
                                                         std::span<const int> folds,
                                                         std::span<const SvmCandidate> candidates) {
  const int fold_count = checked_fold_count(x, labels, folds, candidates);
  const std::size_t count = candidates.size();
  std::vector<ConfusionMatrix> per_job(count * std::size_t(fold_count));
  std::vector<std::atomic<int>> folds_done(count);
  // The lowest candidate known to be perfect; only candidates after it are skipped, so the
  // first perfect one and every one before it are always assessed in full.
  std::atomic<std::size_t> first_perfect = count;
  const auto kappa_of = [&](std::size_t candidate) {
    ConfusionMatrix confusion;
    for (int fold = 0; fold < fold_count; ++fold) {
      confusion += per_job[candidate * std::size_t(fold_count) + std::size_t(fold)];
    }
    return cohen_kappa(confusion);
  };
  parallel_jobs(std::ptrdiff_t(per_job.size()), [&](std::ptrdiff_t job) {
    const std::size_t candidate = std::size_t(job) / std::size_t(fold_count);
    if (candidate > first_perfect.load()) return;
    per_job[std::size_t(job)] =
        validate_fold(x, labels, folds, int(job % fold_count), candidates[candidate]);
    // The job that finishes a candidate's last fold scores it.
    if (folds_done[candidate].fetch_add(1) + 1 < fold_count || kappa_of(candidate) < 1) return;
    std::size_t known = first_perfect.load();
    while (candidate < known && !first_perfect.compare_exchange_weak(known, candidate)) {
    }
  });
  std::vector<double> kappas(count, -std::numeric_limits<double>::infinity());
  for (std::size_t candidate = 0; candidate < count && candidate <= first_perfect; ++candidate) {
    kappas[candidate] = kappa_of(candidate);
  }
  return kappas;
}

}  // namespace reliefseg
