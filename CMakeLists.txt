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

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)  # (its cmeel-cppad has CppAD)
include(crutchgaitDependencies)  # Eigen, Ipopt, toml++, CppAD, SuiteSparse: shared with the installed package
find_package(nlohmann_json 3 REQUIRED)

file(GLOB_RECURSE CRUTCHGAIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/*.cpp)
list(FILTER CRUTCHGAIT_SOURCES EXCLUDE REGEX "/cpp/src/(python|cli)/")
add_library(crutchgait_core STATIC ${CRUTCHGAIT_SOURCES})
add_library(crutchgait::crutchgait ALIAS crutchgait_core)
set_target_properties(crutchgait_core PROPERTIES EXPORT_NAME crutchgait)
target_include_directories(crutchgait_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The version and the source tree's models/ for the programs built here (CLI, Python module, tests); the
# installed library has them compiled in.
target_compile_definitions(
  crutchgait_core PUBLIC $<BUILD_INTERFACE:CRUTCHGAIT_VERSION="${PROJECT_VERSION}">
                         $<BUILD_INTERFACE:CRUTCHGAIT_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models">)
target_compile_definitions(crutchgait_core PRIVATE HAVE_CSTDDEF)
# The public headers include Eigen and CppAD only; Ipopt (only cpp/src/nlp includes it), toml++, SuiteSparse
# and nlohmann_json (header-only, so not part of the installed package's requirements) stay private.
target_compile_features(crutchgait_core PUBLIC cxx_std_17)
target_link_libraries(crutchgait_core PUBLIC Eigen3::Eigen crutchgait::cppad)
target_link_libraries(crutchgait_core PRIVATE PkgConfig::IPOPT tomlplusplus::tomlplusplus crutchgait::suitesparse
                                              $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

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
  get_filename_component(_cppad_lib_dir ${CRUTCHGAIT_CPPAD_LIB} DIRECTORY)
  set(_py_lib "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
  set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN/../cmeel.prefix/lib;${_cppad_lib_dir}")
  set_target_properties(
    crutchgait-solve
    PROPERTIES INSTALL_RPATH "$ORIGIN/../${_py_lib}/site-packages/cmeel.prefix/lib;$ORIGIN/../${_py_lib}/dist-packages/cmeel.prefix/lib;${_cppad_lib_dir}")
  install(TARGETS _core LIBRARY DESTINATION crutchgait COMPONENT python)
  install(TARGETS crutchgait-solve RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR} COMPONENT python)
  install(DIRECTORY models/ DESTINATION crutchgait/models COMPONENT python)
endif()

# The C++ package (headers, static library, CMake package): `cmake --install <build> --component
# development`, or plain `cmake --install <build>` outside pip. The wheel leaves it out (pyproject.toml
# installs the python component only).
include(cmake/crutchgaitInstall.cmake)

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
    target_link_libraries(${test_name} PRIVATE crutchgait_test_support nlohmann_json::nlohmann_json)
    add_test(NAME ${test_name} COMMAND ${test_name})
  endforeach()
  # The installed C++ package used from a project of its own (examples/cpp). A sanitized library needs the
  # sanitizers in the program that links it.
  set(_example_flags "")
  if(CRUTCHGAIT_SANITIZE)
    set(_example_flags "-fsanitize=address,undefined")
  endif()
  add_test(NAME test_installed_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DEXAMPLE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/examples/cpp
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/installed_package_test -DGENERATOR=${CMAKE_GENERATOR}
                   "-DEXAMPLE_FLAGS=${_example_flags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/test_installed_package.cmake)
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
  target_link_libraries(crutchgait-nlp-export PRIVATE crutchgait_core nlohmann_json::nlohmann_json)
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
