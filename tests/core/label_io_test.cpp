#include "reliefseg/core/label_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "reliefseg/core/errors.h"

namespace reliefseg {
namespace {

TEST(LabelIo, RoundTripsAndNamesTheBadLine) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("reliefseg-labels-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::vector<int> labels = {0, 1, 1, -3, 12};
  write_labels(dir / "l.txt", labels);
  EXPECT_EQ(read_labels(dir / "l.txt"), labels);
  std::ofstream(dir / "bad.txt") << "0\n1\n\n1 2\n";
  try {
    read_labels(dir / "bad.txt");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "bad.txt").string() + ":4: expected one integer label, found '1 2'");
  }
  std::filesystem::remove_all(dir);
  EXPECT_EQ(parse_labels("1\n\n0\n", "memory"), (std::vector<int>{1, 0}));
  EXPECT_THROW(parse_labels("1\nx\n", "memory"), InvalidInput);
}

}  // namespace
}  // namespace reliefseg
