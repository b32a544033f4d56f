find_package(benchmark REQUIRED)
add_executable(reliefseg_bench
  bench_io.cpp
  bench_geodesics.cpp
  bench_synth.cpp
  bench_texture.cpp
  bench_classify.cpp
  bench_snake.cpp
  bench_remesh.cpp
  bench_partition.cpp
)
target_link_libraries(reliefseg_bench PRIVATE reliefseg benchmark::benchmark benchmark::benchmark_main)
target_compile_options(reliefseg_bench PRIVATE ${RELIEFSEG_WARNINGS})
target_compile_definitions(reliefseg_bench PRIVATE RELIEFSEG_DATA_DIR="${RELIEFSEG_DATA_DIR}")

# The side-by-side comparison with CGAL's isotropic remeshing, where Debian's libcgal-dev is
# installed (GPL, header-only; never part of the library).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(reliefseg_remesh_vs_cgal remesh_vs_cgal.cpp)
  target_link_libraries(reliefseg_remesh_vs_cgal PRIVATE reliefseg CGAL::CGAL)
  target_compile_definitions(reliefseg_remesh_vs_cgal PRIVATE RELIEFSEG_DATA_DIR="${RELIEFSEG_DATA_DIR}")
else()
  message(STATUS "CGAL not found: reliefseg_remesh_vs_cgal is not built (apt install libcgal-dev)")
endif()

# The Princeton benchmark run of `partition` (issue 9), with CGAL's shape-diameter segmentation
# beside it where CGAL is installed.
add_executable(reliefseg_psb psb_benchmark.cpp)
target_link_libraries(reliefseg_psb PRIVATE reliefseg fmt::fmt)
target_compile_options(reliefseg_psb PRIVATE ${RELIEFSEG_WARNINGS})
if(CGAL_FOUND)
  target_link_libraries(reliefseg_psb PRIVATE CGAL::CGAL)
  target_compile_definitions(reliefseg_psb PRIVATE RELIEFSEG_WITH_CGAL)
endif()

# The relief pipeline's accuracy over the random scene family (issue 26; `make accuracy`): it
# drives the CLI, so that it measures what users run.
add_executable(reliefseg_accuracy relief_accuracy.cpp)
target_link_libraries(reliefseg_accuracy PRIVATE fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(reliefseg_accuracy PRIVATE ${RELIEFSEG_WARNINGS})
