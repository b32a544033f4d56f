find_package(GTest REQUIRED)

add_executable(reliefseg_tests
  core/surface_mesh_test.cpp
  core/editable_mesh_test.cpp
  core/mesh_builder_test.cpp
  core/geometry_test.cpp
  core/topology_test.cpp
  core/surface_point_test.cpp
  core/kd_tree_test.cpp
  core/closest_point_test.cpp
  core/dijkstra_test.cpp
  core/heat_geodesics_test.cpp
  core/io_test.cpp
  core/shared_data_test.cpp
  core/annotations_test.cpp
  core/label_io_test.cpp
  core/npy_test.cpp
  detail/parallel_test.cpp
  synth/relief_scene_test.cpp
  synth/random_scene_test.cpp
  synth/grooved_letters_test.cpp
  synth/texture_bands_test.cpp
  texture/local_properties_test.cpp
  texture/texture_features_test.cpp
  texture/texture_feature_cache_test.cpp
  texture/ball_statistics_test.cpp
  learn/confusion_matrix_test.cpp
  learn/feature_scaling_test.cpp
  learn/svm_classifier_test.cpp
  learn/cross_validation_test.cpp
  learn/feature_selection_test.cpp
  snake/pinch_split_test.cpp
  snake/snake_curve_test.cpp
  snake/energy_terms_test.cpp
  snake/snake_evolution_test.cpp
  relief/marked_regions_test.cpp
  relief/texture_period_test.cpp
  reuse/relief_base_test.cpp
  reuse/height_map_test.cpp
  reuse/relief_transfer_test.cpp
  relief/relief_height_test.cpp
  relief/relief_foot_test.cpp
  relief/relief_wall_test.cpp
  relief/mesh_smoothing_test.cpp
  relief/classified_boundary_test.cpp
  relief/smoothed_boundary_test.cpp
  relief/contour_region_test.cpp
  relief/relief_extraction_test.cpp
  relief/cut_mesh_test.cpp
  relief/relief_classification_test.cpp
  scan/scan_proxy_test.cpp
  scan/proxy_extraction_test.cpp
  scan/proxy_classification_test.cpp
  parts/fs_embedding_test.cpp
  parts/fs_remeshing_test.cpp
  parts/fs_hierarchy_test.cpp
  parts/mapping_distortion_test.cpp
  parts/triangle_distance_test.cpp
  parts/kmeans_segmentation_test.cpp
  parts/boundary_smoothing_test.cpp
  parts/partition_test.cpp
  eval/label_scores_test.cpp
  eval/boundary_distance_test.cpp
  eval/part_scores_test.cpp
  eval/psb_dataset_test.cpp
  apps/cli_test.cpp
  apps/workbench_test.cpp
)
# cpp-httplib includes <resolv.h>, whose macro _res breaks Eigen's headers in a later source.
set_source_files_properties(apps/workbench_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# src/ for the tests of the private helpers in src/detail/.
target_include_directories(reliefseg_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(reliefseg_tests PRIVATE reliefseg reliefseg_commands nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main OpenMP::OpenMP_CXX)
add_dependencies(reliefseg_tests reliefseg_cli)
# The tests' own code is set-up and checks: -O1 compiles it in half the time of Release's -O3
# (the library under test keeps the build's flags).
target_compile_options(reliefseg_tests PRIVATE ${RELIEFSEG_WARNINGS} -O1)
# As the CLI: GoogleTest's and the library's inline code compiled once per 8 test sources.
set_target_properties(reliefseg_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_compile_definitions(reliefseg_tests PRIVATE
  RELIEFSEG_DATA_DIR="${RELIEFSEG_DATA_DIR}"
  RELIEFSEG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RELIEFSEG_CLI="$<TARGET_FILE:reliefseg_cli>")
include(GoogleTest)
# `ctest -j 2` runs two multi-threaded tests on two cores: OpenMP's threads sleep at a barrier
# instead of spinning for the CPU the other test needs (16% less wall time for a pair of slow tests).
set(RELIEFSEG_TEST_ENVIRONMENT OMP_WAIT_POLICY=passive)
gtest_discover_tests(reliefseg_tests PROPERTIES ENVIRONMENT ${RELIEFSEG_TEST_ENVIRONMENT})

# The layering check (cmake/check_layering.cmake, run on every build) refuses an upward
# include: a fixture tree whose core header includes relief.
add_test(NAME Layering.RefusesAnUpwardInclude
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/layering
          -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(Layering.RefusesAnUpwardInclude PROPERTIES
  PASS_REGULAR_EXPRESSION "include/reliefseg/core/upward.h: core includes relief, a module above it")

# End-to-end checks that take tens of seconds: label "slow", run by `make test`, left out of the
# sanitizer build. Their COST starts them, and the browser's test, before the unit tests: a
# fresh clone has no ctest timings, and in declaration order these tests, about 70% of the
# suite's time (ContourStart alone 160-190 s), would start last and leave a core idle.
if(NOT RELIEFSEG_SLOW_TESTS)
  return()
endif()
add_executable(reliefseg_slow_tests relief/relief_classification_slow_test.cpp
  relief/contour_start_slow_test.cpp relief/relief_extraction_slow_test.cpp
  relief/smoothed_boundary_slow_test.cpp parts/partition_slow_test.cpp
  scan/proxy_extraction_slow_test.cpp scan/proxy_classification_slow_test.cpp)
target_include_directories(reliefseg_slow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reliefseg_slow_tests PRIVATE reliefseg GTest::gtest GTest::gtest_main)
target_compile_options(reliefseg_slow_tests PRIVATE ${RELIEFSEG_WARNINGS} -O1)
target_compile_definitions(reliefseg_slow_tests PRIVATE
  RELIEFSEG_DATA_DIR="${RELIEFSEG_DATA_DIR}" RELIEFSEG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(reliefseg_slow_tests PROPERTIES LABELS slow TIMEOUT 1200 COST 100
  ENVIRONMENT ${RELIEFSEG_TEST_ENVIRONMENT})

# The workbench in a real headless browser (web/test/, node's test runner driving Debian's
# chromium through puppeteer-core): label "browser", left out of the sanitizer build. Its
# screenshots and the 1M-triangle open time go to out/workbench/.
add_test(NAME Workbench.Browser COMMAND node --test test/
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/web)
set_tests_properties(Workbench.Browser PROPERTIES LABELS browser TIMEOUT 600 COST 100
  ENVIRONMENT "RELIEFSEG_CLI=$<TARGET_FILE:reliefseg_cli>;RELIEFSEG_SCREENSHOTS=${CMAKE_SOURCE_DIR}/out/workbench")
