find_package(benchmark REQUIRED)
add_executable(reliefseg_bench
  bench_io.cpp
  bench_geodesics.cpp
  bench_synth.cpp
  bench_texture.cpp
  bench_classify.cpp
  bench_snake.cpp
  bench_remesh.cpp
)
target_link_libraries(reliefseg_bench PRIVATE reliefseg benchmark::benchmark benchmark::benchmark_main)
target_compile_options(reliefseg_bench PRIVATE ${RELIEFSEG_WARNINGS})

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
