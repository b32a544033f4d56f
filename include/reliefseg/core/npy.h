#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string_view>

namespace reliefseg {

/// Writes a matrix as a NumPy `.npy` file (format 1.0, little-endian float32, C order), loadable
/// with `numpy.load`; atomically. \throw IoError.
void write_npy(const std::filesystem::path& path, const Eigen::MatrixXd& values);

/// Parses the bytes of a NumPy `.npy` file (format 1.0-3.0) of one or two dimensions (a vector
/// as one column), float32 or float64, little-endian, C order: what write_npy and `numpy.save`
/// of such arrays write. The header is read as NumPy reads it, a dictionary of 'descr',
/// 'fortran_order' and 'shape' of at most 10,000 bytes (NumPy's `max_header_size`).
/// \throw InvalidInput naming `name` and the fault: bad magic, version, header, type, order or
///        shape (each dimension at most 2^31), or a size that does not match the data.
Eigen::MatrixXd parse_npy(std::string_view bytes, std::string_view name);

/// parse_npy on a file's bytes. \throw IoError if it cannot be read; as parse_npy.
Eigen::MatrixXd read_npy(const std::filesystem::path& path);

}  // namespace reliefseg
