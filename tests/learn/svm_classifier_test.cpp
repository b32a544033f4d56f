#include "reliefseg/learn/svm_classifier.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "learn/learn_fixtures.h"
#include "reliefseg/core/errors.h"

namespace reliefseg {
namespace {

TEST(SvmClassifier, RecoversASeparableNonLinearBoundary) {
  const test::PlantedData train = test::planted_circle(600, 0, 1);
  const test::PlantedData held_out = test::planted_circle(400, 0, 2);
  const SvmClassifier svm = SvmClassifier::train(train.x, train.labels, {.c = 100});
  EXPECT_EQ(svm.predict(train.x), train.labels);
  EXPECT_EQ(svm.predict(held_out.x), held_out.labels);
  EXPECT_EQ(svm.dimension(), 2);
  EXPECT_DOUBLE_EQ(svm.parameters().gamma, 0.5);  // 1 / #features
  EXPECT_GT(svm.support_vectors(), 0);
  EXPECT_LT(svm.support_vectors(), 600);
}

TEST(SvmClassifier, DecisionValueIsPositiveForClassOneWhicheverComesFirst) {
  Eigen::MatrixXd x(4, 1);
  x << 0, 1, 10, 11;
  for (const std::vector<int>& labels : {std::vector<int>{0, 0, 1, 1}, {1, 1, 0, 0}}) {
    const SvmClassifier svm = SvmClassifier::train(x, labels);
    const Eigen::VectorXd values = svm.decision_values(x);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(values(i) > 0, labels[std::size_t(i)] == 1) << i;
  }
}

TEST(SvmClassifier, ScalingIsFittedOnTheTrainingData) {
  // The same samples in other units give the same classifier.
  const test::PlantedData data = test::planted_circle(300, 1, 3);
  const Eigen::MatrixXd stretched = (data.x * 1000).array() + 5;
  const SvmClassifier a = SvmClassifier::train(data.x, data.labels);
  const SvmClassifier b = SvmClassifier::train(stretched, data.labels);
  EXPECT_TRUE(a.decision_values(data.x).isApprox(b.decision_values(stretched), 1e-9));
}

TEST(SvmClassifier, ParallelTrainingsMatchSerialOnes) {
  const test::PlantedData data = test::planted_circle(400, 3, 4);
  const Eigen::VectorXd serial = SvmClassifier::train(data.x, data.labels).decision_values(data.x);
  std::vector<Eigen::VectorXd> parallel(8);
#pragma omp parallel for num_threads(4)
  for (int k = 0; k < 8; ++k) {
    parallel[std::size_t(k)] = SvmClassifier::train(data.x, data.labels).decision_values(data.x);
  }
  for (const Eigen::VectorXd& values : parallel) EXPECT_EQ(values, serial);
}

TEST(SvmClassifier, RefusesUnusableTrainingData) {
  Eigen::MatrixXd x(3, 2);
  x << 0, 1, 2, 3, 4, 5;
  EXPECT_THROW(SvmClassifier::train(x, std::vector<int>{1, 1, 1}), InvalidInput);
  EXPECT_THROW(SvmClassifier::train(x, std::vector<int>{0, 1}), InvalidInput);
  EXPECT_THROW(SvmClassifier::train(x, std::vector<int>{0, 1, 2}), InvalidInput);
  EXPECT_THROW(SvmClassifier::train(Eigen::MatrixXd(0, 2), std::vector<int>{}), InvalidInput);
  x(1, 1) = std::nan("");
  EXPECT_THROW(SvmClassifier::train(x, std::vector<int>{0, 1, 1}), InvalidInput);
  x(1, 1) = 3;
  EXPECT_THROW(SvmClassifier::train(x, std::vector<int>{0, 1, 1}, {.c = -1}), SolverError);
  const SvmClassifier svm = SvmClassifier::train(x, std::vector<int>{0, 1, 1});
  EXPECT_THROW(svm.predict(Eigen::MatrixXd(2, 3)), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
