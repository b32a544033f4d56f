#pragma once

#include <Eigen/Core>
#include <filesystem>

namespace reliefseg {

/// Writes a matrix as a NumPy `.npy` file (format 1.0, little-endian float32, C order), loadable
/// with `numpy.load`; atomically. \throw IoError.
void write_npy(const std::filesystem::path& path, const Eigen::MatrixXd& values);

}  // namespace reliefseg
