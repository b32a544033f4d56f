# One libFuzzer binary per reader, instrumented from the top-level options: the mesh readers on
# their sources alone (RELIEFSEG_READER_SOURCES), the annotation readers (spots.json,
# contour.json, labels) and the .npy reader (transfer's heightmap.npy) on the core library.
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
foreach(reader spots curves labels npy)
  add_executable(fuzz_${reader} fuzz_read_annotations.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE RELIEFSEG_FUZZ_READER=parse_${reader})
  target_link_libraries(fuzz_${reader} PRIVATE reliefseg_core)
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
