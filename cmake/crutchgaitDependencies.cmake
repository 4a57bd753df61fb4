# The engine's dependencies as imported targets, found the same way when crutchgait is built and when a
# project uses the installed package (crutchgaitConfig.cmake includes this file):
#   Eigen3::Eigen, PkgConfig::IPOPT, tomlplusplus::tomlplusplus, crutchgait::cppad, crutchgait::suitesparse.
# Eigen and CppAD appear in the public headers; Ipopt, toml++ and SuiteSparse are needed to link the static
# library only.
#
# CppAD comes from the PyPI package cmeel-cppad (headers plus the shared cppad_lib, which holds the graph form
# of tapes that compiled_tape uses). Its include directory, the one containing cppad/, is the first of:
#   - CPPAD_INCLUDE_DIR, if set (-DCPPAD_INCLUDE_DIR=<venv>/lib/python3.11/site-packages/cmeel.prefix/include);
#   - CRUTCHGAIT_CPPAD_INCLUDE_HINT, if that directory exists (the installed package records the one it
#     was built with);
#   - asked of Python: Python_EXECUTABLE, else the python3 on PATH, with cmeel-cppad installed.
include_guard(GLOBAL)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(NOT TARGET PkgConfig::IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
find_package(tomlplusplus 3 REQUIRED)

function(_crutchgait_find_cppad_include out)
  if(CPPAD_INCLUDE_DIR)
    set(${out} "${CPPAD_INCLUDE_DIR}" PARENT_SCOPE)
    return()
  endif()
  if(CRUTCHGAIT_CPPAD_INCLUDE_HINT AND EXISTS "${CRUTCHGAIT_CPPAD_INCLUDE_HINT}/cppad/cppad.hpp")
    set(${out} "${CRUTCHGAIT_CPPAD_INCLUDE_HINT}" PARENT_SCOPE)
    return()
  endif()
  set(python "${Python_EXECUTABLE}")
  if(NOT python)
    find_program(python NAMES python3 python)
  endif()
  if(python)
    execute_process(COMMAND "${python}" "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/find_cppad.py"
                    OUTPUT_VARIABLE include OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
    if(NOT failed)
      set(${out} "${include}" PARENT_SCOPE)
      return()
    endif()
  endif()
  message(FATAL_ERROR "CppAD headers not found: install the PyPI package cmeel-cppad into the Python "
                      "environment (pip install cmeel-cppad) and pass -DPython_EXECUTABLE=<its python>, or "
                      "pass -DCPPAD_INCLUDE_DIR=<dir containing cppad/>")
endfunction()

if(NOT TARGET crutchgait::cppad)
  _crutchgait_find_cppad_include(_crutchgait_cppad_include)
  find_library(CRUTCHGAIT_CPPAD_LIB cppad_lib HINTS "${_crutchgait_cppad_include}/../lib" NO_DEFAULT_PATH)
  if(NOT CRUTCHGAIT_CPPAD_LIB)
    message(FATAL_ERROR "cppad_lib not found next to the CppAD headers ${_crutchgait_cppad_include} "
                        "(expected ${_crutchgait_cppad_include}/../lib/libcppad_lib.so)")
  endif()
  message(STATUS "CppAD: ${_crutchgait_cppad_include}, ${CRUTCHGAIT_CPPAD_LIB}")
  add_library(crutchgait::cppad INTERFACE IMPORTED)
  target_include_directories(crutchgait::cppad SYSTEM INTERFACE "${_crutchgait_cppad_include}")
  target_link_libraries(crutchgait::cppad INTERFACE "${CRUTCHGAIT_CPPAD_LIB}")
endif()

# SuiteSparseQR and CHOLMOD, which it builds on (the active-set diagnosis): Debian's libsuitesparse-dev puts
# the headers in include/suitesparse and installs no CMake package.
if(NOT TARGET crutchgait::suitesparse)
  find_path(SUITESPARSE_INCLUDE_DIR SuiteSparseQR.hpp PATH_SUFFIXES suitesparse REQUIRED)
  find_library(SPQR_LIB spqr REQUIRED)
  find_library(CHOLMOD_LIB cholmod REQUIRED)
  find_library(SUITESPARSECONFIG_LIB suitesparseconfig REQUIRED)
  add_library(crutchgait::suitesparse INTERFACE IMPORTED)
  target_include_directories(crutchgait::suitesparse SYSTEM INTERFACE "${SUITESPARSE_INCLUDE_DIR}")
  target_link_libraries(crutchgait::suitesparse INTERFACE "${SPQR_LIB}" "${CHOLMOD_LIB}" "${SUITESPARSECONFIG_LIB}")
endif()
