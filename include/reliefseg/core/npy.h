#pragma once

#include <Eigen/Core>
#include <filesystem>

namespace reliefseg {

/// Writes a matrix as a NumPy `.npy` file (format 1.0, little-endian float32, C order), loadable
/// with `numpy.load`; atomically. \throw IoError.
void write_npy(const std::filesystem::path& path, const Eigen::MatrixXd& values);

/// Reads a NumPy `.npy` file of one or two dimensions (a vector as one column), float32 or
/// float64, little-endian, C order: what write_npy and `numpy.save` of such arrays write.
/// \throw IoError if it cannot be read; InvalidInput naming the file and the fault on anything
///        else (bad magic, header, type or order; a size that does not match the data).
Eigen::MatrixXd read_npy(const std::filesystem::path& path);

}  // namespace reliefseg
