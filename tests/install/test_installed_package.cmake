# ctest test_installed_package: installs the C++ package of BUILD_DIR into a fresh prefix under WORK_DIR,
# configures and builds the example project EXAMPLE_DIR against it, and runs the example (which checks its
# solution against the known answer). Run by `cmake -P` with those three variables, GENERATOR and
# EXAMPLE_FLAGS (compile and link flags of the example, e.g. the sanitizers of a sanitized build).
foreach(var BUILD_DIR EXAMPLE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "test_installed_package: pass -D${var}=...")
  endif()
endforeach()

function(run_step description)
  message(STATUS "${description}: ${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "${description} failed (${failed})")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --component development)
run_step("configure the example" "${CMAKE_COMMAND}" -S "${EXAMPLE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
         "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_FLAGS=${EXAMPLE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXAMPLE_FLAGS}")
run_step("build the example" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run_step("run the example" "${WORK_DIR}/build/min_time_double_integrator")
# The installed program, with the installed models beside it (share/ is searched before the source tree).
run_step("check a configuration with the installed program" "${CMAKE_COMMAND}" -E env --unset=CRUTCHGAIT_MODELS_DIR
         "${prefix}/bin/crutchgait-solve" --check "${EXAMPLE_DIR}/../swing_through_2d.toml")
