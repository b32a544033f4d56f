#include "reliefseg/core/npy.h"

#include <fmt/format.h>

#include <cstring>

#include "reliefseg/core/io.h"

namespace reliefseg {

void write_npy(const std::filesystem::path& path, const Eigen::MatrixXd& values) {
  std::string header =
      fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}), }}", values.rows(),
                  values.cols());
  // Magic, version 1.0, header length; the header is padded with spaces to a multiple of 64
  // bytes and ends with a newline.
  const std::size_t preamble = 10;
  header.append(64 - (preamble + header.size() + 1) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(char(header.size() & 0xff));
  out.push_back(char(header.size() >> 8));
  out += header;
  const std::size_t start = out.size();
  out.resize(start + 4 * std::size_t(values.size()));
  char* data = out.data() + start;
  for (Eigen::Index r = 0; r < values.rows(); ++r) {
    for (Eigen::Index c = 0; c < values.cols(); ++c, data += 4) {
      const float x = float(values(r, c));
      std::memcpy(data, &x, 4);  // every supported host is little endian
    }
  }
  write_file_atomically(path, out);
}

}  // namespace reliefseg
