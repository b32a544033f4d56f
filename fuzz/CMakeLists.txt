# One libFuzzer binary per reader; the core library is instrumented from the top-level options.
foreach(format Off Obj Ply Stl)
  string(TOLOWER ${format} name)
  add_executable(fuzz_${name} fuzz_read_mesh.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE RELIEFSEG_FUZZ_FORMAT=${format})
  target_link_libraries(fuzz_${name} PRIVATE reliefseg_core)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
