# One libFuzzer binary per reader, on the readers alone (RELIEFSEG_READER_SOURCES), instrumented
# from the top-level options.
list(TRANSFORM RELIEFSEG_READER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE readers)
add_library(reliefseg_readers STATIC ${readers})
target_include_directories(reliefseg_readers PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(reliefseg_readers PUBLIC Eigen3::Eigen fmt::fmt PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(reliefseg_readers PRIVATE ${RELIEFSEG_WARNINGS})
foreach(format Off Obj Ply Stl)
  string(TOLOWER ${format} name)
  add_executable(fuzz_${name} fuzz_read_mesh.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE RELIEFSEG_FUZZ_FORMAT=${format})
  target_link_libraries(fuzz_${name} PRIVATE reliefseg_readers)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
