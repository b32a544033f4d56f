cmake_minimum_required(VERSION 3.25)
project(reliefseg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RELIEFSEG_TESTS "Build the tests" ON)
option(RELIEFSEG_SLOW_TESTS "Build the end-to-end tests labelled slow (with RELIEFSEG_TESTS)" ON)
option(RELIEFSEG_BENCH "Build the benchmarks" OFF)
option(RELIEFSEG_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(RELIEFSEG_PYTHON "Build the Python module (pybind11, numpy)" ON)
option(RELIEFSEG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(RELIEFSEG_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test meshes")

if(RELIEFSEG_PYTHON)
  # The module links the static libraries, so they are position-independent.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PNG REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)

# Designated initialisers may leave members at their defaults (the API's habit). GCC 12 reports
# false positives for maybe-uninitialized inside Eigen's fixed-size types and for restrict in
# std::string concatenation (GCC bug 105329).
set(RELIEFSEG_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND RELIEFSEG_WARNINGS -Wno-maybe-uninitialized -Wno-restrict)
endif()
if(RELIEFSEG_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RELIEFSEG_SANITIZE)
  # Without UBSan's null and alignment checks (a check at every dereference: a fifth of the
  # build's compile time and 40% of the tests' run time): AddressSanitizer reports a null
  # dereference, and the fuzzers (clang, every UBSan check) check alignment in the readers,
  # where raw bytes become numbers.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment
    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The mesh readers and the mesh they build: all the fuzzers compile (fuzz/CMakeLists.txt).
set(RELIEFSEG_READER_SOURCES
  src/core/surface_mesh.cpp
  src/core/mesh_builder.cpp
  src/core/io/io.cpp
  src/core/io/off.cpp
  src/core/io/obj.cpp
  src/core/io/ply.cpp
  src/core/io/stl.cpp
)
# One static library per module, each linking the modules it builds on, in the layering order
# of CONVENTIONS.md (core, texture, learn, snake, relief, parts, reuse, scan, eval, synth): a call into a
# module above fails to link, and reliefseg_layering (cmake/check_layering.cmake) fails the
# build on an include of one. src/ is the modules' private include directory (detail/: core's
# internal helpers, shared by the modules). Each compiles as unity translation units of 8
# sources (half the compile time of one per source, in Release and in the sanitizer build).
function(reliefseg_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;USES")
  add_library(reliefseg_${name} STATIC ${arg_SOURCES})
  target_include_directories(reliefseg_${name} PUBLIC include PRIVATE src)
  target_link_libraries(reliefseg_${name} PUBLIC ${arg_USES}
    PRIVATE nanoflann::nanoflann nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
  target_compile_options(reliefseg_${name} PRIVATE ${RELIEFSEG_WARNINGS})
  set_target_properties(reliefseg_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  add_dependencies(reliefseg_${name} reliefseg_layering)
endfunction()
add_custom_target(reliefseg_layering
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake
  COMMENT "Checking the module layering")

# The core: mesh, I/O, geometry, spatial search, geodesics.
reliefseg_module(core USES Eigen3::Eigen fmt::fmt SOURCES
  ${RELIEFSEG_READER_SOURCES}
  src/core/editable_mesh.cpp
  src/core/geometry.cpp
  src/core/topology.cpp
  src/core/surface_point.cpp
  src/core/kd_tree.cpp
  src/core/closest_point.cpp
  src/core/dijkstra.cpp
  src/core/heat_geodesics.cpp
  src/core/io/writers.cpp
  src/core/annotations.cpp
  src/core/label_io.cpp
  src/core/npy.cpp
  src/core/png.cpp
)
target_link_libraries(reliefseg_core PRIVATE PNG::PNG)
reliefseg_module(texture USES reliefseg_core SOURCES
  src/texture/local_properties.cpp
  src/texture/neighbourhoods.cpp
  src/texture/ball_statistics.cpp
  src/texture/texture_features.cpp
  src/texture/texture_feature_cache.cpp
)
reliefseg_module(learn USES reliefseg_core SOURCES
  src/learn/confusion_matrix.cpp
  src/learn/feature_scaling.cpp
  src/learn/svm_classifier.cpp
  src/learn/cross_validation.cpp
  src/learn/feature_selection.cpp
  src/learn/svm_grid_search.cpp
)
target_link_libraries(reliefseg_learn PRIVATE ${LIBSVM_LIBRARY})
target_include_directories(reliefseg_learn SYSTEM PRIVATE ${LIBSVM_INCLUDE_DIR})
reliefseg_module(snake USES reliefseg_core SOURCES
  src/snake/pinch_split.cpp
  src/snake/snake_curve.cpp
  src/snake/energy_terms.cpp
  src/snake/snake_evolution.cpp
)
reliefseg_module(relief USES reliefseg_texture reliefseg_learn reliefseg_snake SOURCES
  src/relief/training_samples.cpp
  src/relief/relief_classification.cpp
  src/relief/feature_kappa_table.cpp
  src/relief/marked_regions.cpp
  src/relief/texture_period.cpp
  src/relief/contour.cpp
  src/relief/contour_region.cpp
  src/relief/relief_height.cpp
  src/relief/relief_foot.cpp
  src/relief/relief_wall.cpp
  src/relief/contour_optimisation.cpp
  src/relief/mesh_smoothing.cpp
  src/relief/smoothed_boundary.cpp
  src/relief/classified_boundary.cpp
  src/relief/cut_mesh.cpp
  src/relief/relief_extraction.cpp
)
reliefseg_module(parts USES reliefseg_texture SOURCES
  src/parts/input_surface.cpp
  src/parts/fs_embedding.cpp
  src/parts/fs_remeshing.cpp
  src/parts/fs_quality.cpp
  src/parts/fs_hierarchy.cpp
  src/parts/mapping_distortion.cpp
  src/parts/triangle_distance.cpp
  src/parts/kmeans_segmentation.cpp
  src/parts/boundary_smoothing.cpp
  src/parts/partition.cpp
)
reliefseg_module(reuse USES reliefseg_relief reliefseg_parts SOURCES
  src/reuse/relief_base.cpp
  src/reuse/conformal_flattening.cpp
  src/reuse/height_map.cpp
  src/reuse/relief_transfer.cpp
)
reliefseg_module(scan USES reliefseg_relief reliefseg_parts SOURCES
  src/scan/scan_proxy.cpp
  src/scan/proxy_extraction.cpp
  src/scan/proxy_classification.cpp
)
reliefseg_module(eval USES reliefseg_learn SOURCES
  src/eval/label_scores.cpp
  src/eval/boundary_distance.cpp
  src/eval/part_scores.cpp
  src/eval/psb_dataset.cpp
)
reliefseg_module(synth USES reliefseg_core SOURCES
  src/synth/primitives.cpp
  src/synth/shapes.cpp
  src/synth/textures.cpp
  src/synth/iso_contours.cpp
  src/synth/relief_scene.cpp
  src/synth/random_scene.cpp
  src/synth/grooved_letters.cpp
  src/synth/texture_bands.cpp
)
# Two sources stay out of the unity units: a private type in a member (GCC's subobject-linkage
# warning) and a constant of the same name as kmeans_segmentation.cpp's.
set_source_files_properties(src/core/heat_geodesics.cpp src/parts/boundary_smoothing.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The whole library.
add_library(reliefseg INTERFACE)
target_link_libraries(reliefseg INTERFACE reliefseg_core reliefseg_texture reliefseg_learn
  reliefseg_snake reliefseg_relief reliefseg_parts reliefseg_reuse reliefseg_scan reliefseg_eval reliefseg_synth)

# The JSON reports of the library's results, the CLI's and the Python module's.
add_library(reliefseg_reports STATIC apps/reliefseg/reports.cpp)
target_link_libraries(reliefseg_reports PUBLIC reliefseg nlohmann_json::nlohmann_json)
target_compile_options(reliefseg_reports PRIVATE ${RELIEFSEG_WARNINGS})

# The workbench page (web/): bundled by esbuild from the npm packages scripts/setup installs
# (web/package-lock.json), then embedded in the binary, so that it serves no file from disk.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
set(RELIEFSEG_ESBUILD ${CMAKE_SOURCE_DIR}/web/node_modules/.bin/esbuild)
if(NOT EXISTS ${RELIEFSEG_ESBUILD})
  message(FATAL_ERROR "${RELIEFSEG_ESBUILD} is missing: run scripts/setup (npm ci in web/)")
endif()
set(RELIEFSEG_WEB_SOURCES web/src/main.js web/src/api.js web/src/viewer.js web/src/tools.js)
set(RELIEFSEG_APP_JS ${CMAKE_BINARY_DIR}/web/app.js)
add_custom_command(OUTPUT ${RELIEFSEG_APP_JS}
  COMMAND ${RELIEFSEG_ESBUILD} ${CMAKE_SOURCE_DIR}/web/src/main.js --bundle --minify
    --format=esm --log-level=warning --outfile=${RELIEFSEG_APP_JS}
  DEPENDS ${RELIEFSEG_WEB_SOURCES} web/package-lock.json
  COMMENT "Bundling the workbench page")
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_BINARY_DIR}/web_assets.cpp
    "-DFILES=/=${CMAKE_SOURCE_DIR}/web/index.html\;/style.css=${CMAKE_SOURCE_DIR}/web/style.css\;/app.js=${RELIEFSEG_APP_JS}"
    -P ${CMAKE_SOURCE_DIR}/cmake/embed_web.cmake
  DEPENDS ${RELIEFSEG_APP_JS} web/index.html web/style.css cmake/embed_web.cmake)

# The CLI's subcommands and the workbench, a library so that the tests can serve in-process.
add_library(reliefseg_commands STATIC
  apps/reliefseg/cli.cpp
  apps/reliefseg/info.cpp
  apps/reliefseg/convert.cpp
  apps/reliefseg/synth.cpp
  apps/reliefseg/features.cpp
  apps/reliefseg/classify.cpp
  apps/reliefseg/kappa_table.cpp
  apps/reliefseg/extract.cpp
  apps/reliefseg/remesh.cpp
  apps/reliefseg/partition.cpp
  apps/reliefseg/relief_base.cpp
  apps/reliefseg/transfer.cpp
  apps/reliefseg/score.cpp
  apps/reliefseg/score_parts.cpp
  apps/reliefseg/serve.cpp
  apps/reliefseg/workbench.cpp
  ${CMAKE_BINARY_DIR}/web_assets.cpp
)
target_include_directories(reliefseg_commands PUBLIC apps/reliefseg)
target_link_libraries(reliefseg_commands PUBLIC reliefseg reliefseg_reports spdlog::spdlog
  nlohmann_json::nlohmann_json CLI11::CLI11 PkgConfig::HTTPLIB)
target_compile_options(reliefseg_commands PRIVATE ${RELIEFSEG_WARNINGS})
# Every subcommand's source compiled CLI11's inline definitions (header-only, used in each) at
# -O3 again: the CLI is one unity translation unit per 7 sources.
set_target_properties(reliefseg_commands PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
# The page's bytes in a unit of their own; the workbench's State holds private types (GCC's
# subobject-linkage warning inside a unity unit).
set_source_files_properties(${CMAKE_BINARY_DIR}/web_assets.cpp apps/reliefseg/workbench.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(reliefseg_cli apps/reliefseg/main.cpp)
set_target_properties(reliefseg_cli PROPERTIES OUTPUT_NAME reliefseg)
target_link_libraries(reliefseg_cli PRIVATE reliefseg_commands)
target_compile_options(reliefseg_cli PRIVATE ${RELIEFSEG_WARNINGS})
if(RELIEFSEG_SANITIZE)
  # The CLI's own code is glue; instrumenting CLI11 at -O1 takes 53 s per translation unit,
  # at -O0 20 s. The library it calls keeps the build's -O1.
  target_compile_options(reliefseg_commands PRIVATE -O0)
  target_compile_options(reliefseg_cli PRIVATE -O0)
endif()

if(RELIEFSEG_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RELIEFSEG_PYTHON)
  add_subdirectory(python)
endif()
if(RELIEFSEG_BENCH)
  add_subdirectory(bench)
endif()
if(RELIEFSEG_FUZZ)
  add_subdirectory(fuzz)
endif()
