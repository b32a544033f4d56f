#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

namespace reliefseg::test {

/// Samples with planted structure: the class is 1 inside the circle x0^2 + x1^2 < 0.5 (a
/// boundary no single column and no linear SVM separates), columns 2.. are uniform noise.
struct PlantedData {
  Eigen::MatrixXd x;
  std::vector<int> labels;
};

inline PlantedData planted_circle(int samples, int noise_columns, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  PlantedData data{Eigen::MatrixXd(samples, 2 + noise_columns), {}};
  for (int i = 0; i < samples; ++i) {
    double r2 = 0;
    do {  // keep a margin around the circle so the classes are separable
      for (int j = 0; j < 2; ++j) data.x(i, j) = uniform(random);
      r2 = data.x(i, 0) * data.x(i, 0) + data.x(i, 1) * data.x(i, 1);
    } while (std::abs(r2 - 0.5) < 0.08);
    for (int j = 2; j < data.x.cols(); ++j) data.x(i, j) = uniform(random);
    data.labels.push_back(r2 < 0.5);
  }
  return data;
}

}  // namespace reliefseg::test
