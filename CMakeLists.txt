cmake_minimum_required(VERSION 3.20)
project(crutchgait VERSION 0.1.0 LANGUAGES CXX)

# One build: the C++ library, the CLI, the C++ tests with their fixtures and (when built by pip) the Python
# module.
option(CRUTCHGAIT_BUILD_TESTS "Build the C++ tests and register them with ctest" ON)
option(CRUTCHGAIT_BUILD_PYTHON "Build the pybind11 module" ON)
option(CRUTCHGAIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra)
if(CRUTCHGAIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)

# CppAD comes from the PyPI package cmeel-cppad, whose prefix lives next to the installed `cmeel` package
# (inside pip's isolated build environment when built by pip). Most of it is headers; its graph
# representation (used to translate tapes into compiled_tape's instructions) is in the shared cppad_lib.
if(NOT CPPAD_INCLUDE_DIR)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/scripts/find_cppad.py"
    OUTPUT_VARIABLE CPPAD_INCLUDE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _cppad_found)
  if(NOT _cppad_found EQUAL 0)
    message(FATAL_ERROR "CppAD headers not found: install the PyPI package cmeel-cppad "
                        "(pip install cmeel-cppad) or pass -DCPPAD_INCLUDE_DIR=<dir containing cppad/>")
  endif()
endif()
message(STATUS "CppAD headers: ${CPPAD_INCLUDE_DIR}")
find_library(CPPAD_LIB cppad_lib HINTS ${CPPAD_INCLUDE_DIR}/../lib NO_DEFAULT_PATH REQUIRED)

file(GLOB_RECURSE CRUTCHGAIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/*.cpp)
list(FILTER CRUTCHGAIT_SOURCES EXCLUDE REGEX "/cpp/src/(python|cli)/")
add_library(crutchgait_core STATIC ${CRUTCHGAIT_SOURCES})
target_include_directories(crutchgait_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
target_include_directories(crutchgait_core SYSTEM PUBLIC ${CPPAD_INCLUDE_DIR})
target_compile_definitions(crutchgait_core PUBLIC CRUTCHGAIT_VERSION="${PROJECT_VERSION}"
                           CRUTCHGAIT_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
# Ipopt headers stay private: only cpp/src/nlp includes them.
target_compile_definitions(crutchgait_core PRIVATE HAVE_CSTDDEF)
target_link_libraries(crutchgait_core PUBLIC Eigen3::Eigen ${CPPAD_LIB} PRIVATE PkgConfig::IPOPT)
target_link_libraries(crutchgait_core PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
# SuiteSparseQR and CHOLMOD, which it builds on (the active-set diagnosis, nlp/active_set_diagnosis.hpp):
# Debian's libsuitesparse-dev puts the headers in include/suitesparse and installs no CMake package.
find_path(SUITESPARSE_INCLUDE_DIR SuiteSparseQR.hpp PATH_SUFFIXES suitesparse REQUIRED)
find_library(SPQR_LIB spqr REQUIRED)
find_library(CHOLMOD_LIB cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIB suitesparseconfig REQUIRED)
target_include_directories(crutchgait_core SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(crutchgait_core PRIVATE ${SPQR_LIB} ${CHOLMOD_LIB} ${SUITESPARSECONFIG_LIB})

add_executable(crutchgait-solve ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/cli/main.cpp)
target_link_libraries(crutchgait-solve PRIVATE crutchgait_core)

if(CRUTCHGAIT_BUILD_PYTHON)
  if(NOT pybind11_DIR)
    execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                    OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB CRUTCHGAIT_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/python/*.cpp)
  pybind11_add_module(_core ${CRUTCHGAIT_PY_SOURCES})
  target_link_libraries(_core PRIVATE crutchgait_core)
endif()

if(SKBUILD)
  # Installed binaries find cppad_lib in the cmeel-cppad package installed next to them (a runtime
  # dependency; site-packages in a venv or ~/.local, dist-packages for Debian's system Python), and where
  # they were linked against it (the same package when built without build isolation).
  get_filename_component(_cppad_lib_dir ${CPPAD_LIB} DIRECTORY)
  set(_py_lib "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
  set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN/../cmeel.prefix/lib;${_cppad_lib_dir}")
  set_target_properties(
    crutchgait-solve
    PROPERTIES INSTALL_RPATH "$ORIGIN/../${_py_lib}/site-packages/cmeel.prefix/lib;$ORIGIN/../${_py_lib}/dist-packages/cmeel.prefix/lib;${_cppad_lib_dir}")
  install(TARGETS _core LIBRARY DESTINATION crutchgait)
  install(TARGETS crutchgait-solve RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
  install(DIRECTORY models/ DESTINATION crutchgait/models)
endif()

if(CRUTCHGAIT_BUILD_TESTS)
  # Test fixtures (random models, analytic optimal control problems, a synthetic result): built for the tests
  # and the benchmarks that use them, never part of crutchgait_core or of the installed package.
  file(GLOB CRUTCHGAIT_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/support/src/*.cpp)
  add_library(crutchgait_test_support STATIC ${CRUTCHGAIT_TEST_SUPPORT_SOURCES})
  target_include_directories(crutchgait_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/support/include)
  target_link_libraries(crutchgait_test_support PUBLIC crutchgait_core)
  if(CRUTCHGAIT_BUILD_PYTHON)
    # The same fixtures for the Python tests: the module crutchgait_test_support in <build>/test_support
    # (found by tests/support/find_test_support.py), not installed.
    pybind11_add_module(crutchgait_test_support_python ${CMAKE_CURRENT_SOURCE_DIR}/tests/support/python/module.cpp)
    set_target_properties(crutchgait_test_support_python PROPERTIES OUTPUT_NAME crutchgait_test_support
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_support)
    target_link_libraries(crutchgait_test_support_python PRIVATE crutchgait_test_support)
  endif()

  enable_testing()
  find_path(DOCTEST_INCLUDE_DIR doctest/doctest.h REQUIRED)
  # doctest's main() and runner, compiled once for all the test programs.
  add_library(crutchgait_doctest_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/doctest_main.cpp)
  target_include_directories(crutchgait_doctest_main PRIVATE ${DOCTEST_INCLUDE_DIR})
  file(GLOB CRUTCHGAIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/test_*.cpp)
  foreach(test_source ${CRUTCHGAIT_TESTS})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(${test_name} ${test_source} $<TARGET_OBJECTS:crutchgait_doctest_main>)
    target_include_directories(${test_name} PRIVATE ${DOCTEST_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp)
    target_link_libraries(${test_name} PRIVATE crutchgait_test_support)
    add_test(NAME ${test_name} COMMAND ${test_name})
  endforeach()
endif()

# C++ benchmark programs (run by the benchmark scripts, not by ctest). Those that use the test fixtures
# (crutchgait/testing/...) are built only with the tests, which build the fixtures.
option(CRUTCHGAIT_BUILD_BENCHMARKS "Build the C++ benchmark programs in benchmarks/" ON)
if(CRUTCHGAIT_BUILD_BENCHMARKS)
  file(GLOB CRUTCHGAIT_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bench_*.cpp)
  foreach(bench_source ${CRUTCHGAIT_BENCHMARKS})
    get_filename_component(bench_name ${bench_source} NAME_WE)
    file(STRINGS ${bench_source} _uses_fixtures REGEX "#include \"crutchgait/testing/")
    if(_uses_fixtures AND NOT TARGET crutchgait_test_support)
      message(STATUS "${bench_name} uses the test fixtures: built with CRUTCHGAIT_BUILD_TESTS=ON only")
      continue()
    endif()
    add_executable(${bench_name} ${bench_source})
    if(_uses_fixtures)
      target_link_libraries(${bench_name} PRIVATE crutchgait_test_support)
    else()
      target_link_libraries(${bench_name} PRIVATE crutchgait_core)
    endif()
  endforeach()
  # The NLP exporter for benchmarks/bench_casadi_gait.py (CppAD's JSON writer is in cppad_lib too).
  add_executable(crutchgait-nlp-export ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/nlp_export.cpp)
  target_link_libraries(crutchgait-nlp-export PRIVATE crutchgait_core)
endif()

# Teaching examples (short programs; the tests run them).
file(GLOB CRUTCHGAIT_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.cpp)
foreach(example_source ${CRUTCHGAIT_EXAMPLES})
  get_filename_component(example_name ${example_source} NAME_WE)
  add_executable(example_${example_name} ${example_source})
  target_link_libraries(example_${example_name} PRIVATE crutchgait_core)
  if(CRUTCHGAIT_BUILD_TESTS)
    add_test(NAME example_${example_name} COMMAND example_${example_name} --check)
  endif()
endforeach()
