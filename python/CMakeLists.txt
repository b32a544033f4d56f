# The Python module `reliefseg` (pybind11 and numpy from Debian): the compiled `_reliefseg`
# and the package's Python files, laid out in ${CMAKE_BINARY_DIR}/python so that the build tree
# imports as is (PYTHONPATH=build/release/python), and installed by `cmake --install`.
# Debian's Python, which the setup's python3-* packages serve, unless -DPython_EXECUTABLE names
# another (a python3 earlier on PATH, such as pyenv's, has no numpy).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
find_package(Python COMPONENTS Interpreter Development.Module NumPy REQUIRED)

set(RELIEFSEG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/reliefseg)
pybind11_add_module(reliefseg_python module.cpp mesh.cpp relief.cpp parts.cpp)
# One unity unit: pybind11's headers compiled once (26 s of CPU here against 49 s for the four).
set_target_properties(reliefseg_python PROPERTIES OUTPUT_NAME _reliefseg UNITY_BUILD ON
  LIBRARY_OUTPUT_DIRECTORY ${RELIEFSEG_PYTHON_DIR})
target_link_libraries(reliefseg_python PRIVATE reliefseg reliefseg_reports)
target_include_directories(reliefseg_python PRIVATE ${PROJECT_SOURCE_DIR}/apps/reliefseg)
target_compile_options(reliefseg_python PRIVATE ${RELIEFSEG_WARNINGS})

set(RELIEFSEG_PYTHON_FILES __init__.py __init__.pyi batch.py py.typed)
set(copied)
foreach(file ${RELIEFSEG_PYTHON_FILES})
  add_custom_command(OUTPUT ${RELIEFSEG_PYTHON_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/reliefseg/${file} ${RELIEFSEG_PYTHON_DIR}/${file}
    DEPENDS reliefseg/${file})
  list(APPEND copied ${RELIEFSEG_PYTHON_DIR}/${file})
endforeach()
add_custom_target(reliefseg_python_files ALL DEPENDS ${copied})

# Under the install prefix where Debian's Python looks (/usr/local/lib/python3.11/dist-packages).
set(RELIEFSEG_PYTHON_INSTALL_DIR
  "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages/reliefseg"
  CACHE PATH "where cmake --install puts the Python package, under the prefix")
install(TARGETS reliefseg_python LIBRARY DESTINATION ${RELIEFSEG_PYTHON_INSTALL_DIR})
list(TRANSFORM RELIEFSEG_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/reliefseg/)
install(FILES ${RELIEFSEG_PYTHON_FILES} DESTINATION ${RELIEFSEG_PYTHON_INSTALL_DIR})

if(RELIEFSEG_TESTS)
  # One CTest test per pytest file, so that `ctest -j` runs them side by side.
  file(GLOB RELIEFSEG_PYTHON_TESTS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test ${RELIEFSEG_PYTHON_TESTS})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RELIEFSEG_BUILD_DIR=${CMAKE_BINARY_DIR};RELIEFSEG_CLI=$<TARGET_FILE:reliefseg_cli>;RELIEFSEG_DATA_DIR=${RELIEFSEG_DATA_DIR};OMP_WAIT_POLICY=passive")
  endforeach()
endif()
