find_package(benchmark REQUIRED)
add_executable(reliefseg_bench
  bench_io.cpp
  bench_geodesics.cpp
  bench_synth.cpp
  bench_texture.cpp
  bench_classify.cpp
  bench_snake.cpp
)
target_link_libraries(reliefseg_bench PRIVATE reliefseg benchmark::benchmark benchmark::benchmark_main)
target_compile_options(reliefseg_bench PRIVATE ${RELIEFSEG_WARNINGS})
