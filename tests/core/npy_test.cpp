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

/// A format 2.0 file: its header's length takes four bytes.
std::string version2(const std::string& header, std::size_t data) {
  std::string bytes("\x93NUMPY\x02\x00", 8);
  for (int k = 0; k < 4; ++k) bytes.push_back(char(header.size() >> (8 * k) & 0xff));
  return bytes + header + std::string(data, '\0');
}

TEST(Npy, ReadsTheHeaderAsADictionaryInAnyOrderAndQuoting) {
  const Eigen::MatrixXd v = parse_npy(
      version2("{\"shape\": ( 1 , 2 ), \"fortran_order\": False, \"descr\": \"<f4\"}\n", 8), "v");
  ASSERT_EQ(v.rows(), 1);
  ASSERT_EQ(v.cols(), 2);
  EXPECT_EQ(v(0, 1), 0);
}

TEST(Npy, RefusesHostileHeadersWithAMessage) {
  const auto refused = [](const std::string& bytes, const std::string& words) {
    try {
      parse_npy(bytes, "hostile.npy");
      ADD_FAILURE() << words;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("hostile.npy: not a readable .npy file: " + words),
                std::string::npos)
          << e.what();
    }
  };
  const std::string fields = "{'descr': '<f4', 'fortran_order': False, 'shape': ";
  // Two million digits in the shape: a regular expression's backtracking overflowed the stack
  // on this (a crash of `transfer`); NumPy reads no header over 10,000 bytes.
  refused(version2(fields + "(" + std::string(2000000, '1') + "), }\n", 4), "a header of");
  refused(version2(fields + "(99999999999999999999999, 1), }\n", 4), "shape");  // was "stoull"
  refused(version2(fields + "(4294967296, 0), }\n", 0), "shape");
  refused(version2(fields + "(1, x), }\n", 4), "shape");  // was read as (1,)
  refused(version2(fields + "(), }\n", 4), "shape");
  refused(version2(fields + "[1, 1], }\n", 4), "a shape that is no tuple");
  refused(version2("{'descr': <f4, 'fortran_order': False, 'shape': (1,)}", 4),
          "a descr that is not a quoted string");
  refused(version2("{'descr': '>f4', 'fortran_order': False, 'shape': (1,)}", 4), "type >f4");
  refused(version2("{'descr': '<f4', 'fortran_order': 0, 'shape': (1,)}", 4),
          "a fortran_order that is neither True nor False");
  refused(version2("{'descr': '<f4', 'shape': (1,)}", 4), "a header without fortran_order");
  refused(std::string("\x93NUMPY\x04\x00\x00\x00", 10), "format version 4");
}

}  // namespace
}  // namespace reliefseg
