find_package(GTest REQUIRED)

add_executable(reliefseg_tests
  core/surface_mesh_test.cpp
  core/mesh_builder_test.cpp
  core/geometry_test.cpp
  core/topology_test.cpp
  core/surface_point_test.cpp
  core/kd_tree_test.cpp
  core/closest_point_test.cpp
  core/dijkstra_test.cpp
  core/heat_geodesics_test.cpp
)
target_include_directories(reliefseg_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reliefseg_tests PRIVATE reliefseg GTest::gtest GTest::gtest_main)
target_compile_options(reliefseg_tests PRIVATE ${RELIEFSEG_WARNINGS})
target_compile_definitions(reliefseg_tests PRIVATE
  RELIEFSEG_DATA_DIR="${RELIEFSEG_DATA_DIR}"
  RELIEFSEG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(reliefseg_tests)
