#include "reliefseg/core/npy.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "reliefseg/core/errors.h"
#include "reliefseg/core/io.h"

namespace reliefseg {
namespace {

namespace fs = std::filesystem;

/// A fresh folder for the test's files, removed after it.
class NpyFolder {
 public:
  NpyFolder() : path_(fs::temp_directory_path() / ("reliefseg-npy-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~NpyFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(Npy, ReadsWhatItWritesNaNIncluded) {
  const NpyFolder dir;
  Eigen::MatrixXd values(2, 3);
  values << 1, -2.5, std::numeric_limits<double>::quiet_NaN(), 4, 5, 6;
  write_npy(dir.path() / "a.npy", values);
  const Eigen::MatrixXd back = read_npy(dir.path() / "a.npy");
  ASSERT_EQ(back.rows(), 2);
  ASSERT_EQ(back.cols(), 3);
  EXPECT_TRUE(std::isnan(back(0, 2)));
  EXPECT_EQ(back(0, 1), -2.5);
  EXPECT_EQ(back(1, 2), 6);
}

TEST(Npy, ReadsAFloat64VectorAsOneColumn) {
  const NpyFolder dir;
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }";
  header.append(64 - (10 + header.size() + 1) % 64, ' ');
  header.push_back('\n');
  std::string bytes("\x93NUMPY\x01\x00", 8);
  bytes.push_back(char(header.size()));
  bytes.push_back(0);
  bytes += header;
  const double data[2] = {0.25, -8};
  bytes.append(reinterpret_cast<const char*>(data), sizeof data);
  write_file_atomically(dir.path() / "v.npy", bytes);
  const Eigen::MatrixXd v = read_npy(dir.path() / "v.npy");
  ASSERT_EQ(v.rows(), 2);
  ASSERT_EQ(v.cols(), 1);
  EXPECT_EQ(v(1, 0), -8);
}

TEST(Npy, RefusesWhatItCannotRead) {
  const NpyFolder dir;
  const auto refused = [&](const std::string& bytes, const std::string& words) {
    write_file_atomically(dir.path() / "bad.npy", bytes);
    try {
      read_npy(dir.path() / "bad.npy");
      ADD_FAILURE() << words;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("not numpy", "no NumPy magic");
  const auto file = [](const std::string& header, std::size_t data) {
    std::string bytes("\x93NUMPY\x01\x00", 8);
    bytes.push_back(char(header.size()));
    bytes.push_back(0);
    return bytes + header + std::string(data, '\0');
  };
  refused(file("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }", 12), "12 bytes");
  refused(file("{'descr': '<f8', 'fortran_order': False, 'shape': (2147483648, 2147483648), }", 0),
          "0 bytes");  // the product of the sizes does not wrap round to the data's
  refused(file("{'descr': '<i4', 'fortran_order': False, 'shape': (1,), }", 4), "type");
  refused(file("{'descr': '<f4', 'fortran_order': True, 'shape': (1,), }", 4), "Fortran");
  refused(file("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 1, 1), }", 4), "shape");
  refused(std::string("\x93NUMPY\x01\x00\x40\x00{'descr'", 17), "truncated");
  EXPECT_THROW(read_npy(dir.path() / "missing.npy"), IoError);
}

}  // namespace
}  // namespace reliefseg
