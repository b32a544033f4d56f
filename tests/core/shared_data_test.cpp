// Every mesh of ../shared/data loads as a valid manifold mesh with the size its header states.
#include <gtest/gtest.h>

#include "reliefseg/core/io.h"
#include "reliefseg/core/topology.h"
#include "test_support.h"

namespace reliefseg {
namespace {

namespace fs = std::filesystem;

TEST(SharedData, EveryMeshLoadsWithItsStatedCounts) {
  ASSERT_TRUE(fs::is_directory(test::data_dir())) << test::data_dir() << " is missing";
  for (const auto& [folder, count] : test::shared_mesh_folders()) {
    std::size_t meshes = 0;
    for (const auto& entry : fs::recursive_directory_iterator(test::data_dir() / folder)) {
      if (entry.path().extension() != ".off") continue;
      SCOPED_TRACE(entry.path().string());
      const BuiltMesh built = read_mesh(entry.path());
      test::expect_valid_connectivity(built.mesh);
      EXPECT_TRUE(built.report.is_manifold());
      EXPECT_EQ(built.mesh.n_vertices(), built.report.input_vertices);
      EXPECT_EQ(built.mesh.n_faces(), built.report.input_faces);
      EXPECT_EQ(connected_components(built.mesh).count, 1u);
      ++meshes;
    }
    EXPECT_EQ(meshes, count) << folder;
  }
}

}  // namespace
}  // namespace reliefseg
