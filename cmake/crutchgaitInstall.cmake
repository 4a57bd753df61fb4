# Install rules of the C++ package (component `development`): the public headers, the static core library
# and a CMake package, so that `find_package(crutchgait)` gives the imported target crutchgait::crutchgait
# with its usage requirements (crutchgaitDependencies.cmake finds them on the user's machine).
include(CMakePackageConfigHelpers)

set(CRUTCHGAIT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/crutchgait)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/cpp/include/crutchgait DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT development)
install(TARGETS crutchgait_core EXPORT crutchgaitTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        COMPONENT development)
# The command-line program and the models it reads (found beside it: <prefix>/share/crutchgait/models).
install(TARGETS crutchgait-solve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT development)
if(NOT SKBUILD)  # the wheel's program has its own RPATH (CMakeLists.txt); this one keeps where it linked
  get_filename_component(_installed_cppad_lib_dir ${CRUTCHGAIT_CPPAD_LIB} DIRECTORY)
  set_target_properties(crutchgait-solve PROPERTIES INSTALL_RPATH "${_installed_cppad_lib_dir}")
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/crutchgait/models
        COMPONENT development)
install(EXPORT crutchgaitTargets NAMESPACE crutchgait:: DESTINATION ${CRUTCHGAIT_INSTALL_CMAKEDIR}
        COMPONENT development)

# The CppAD headers this build used: the installed package's first guess on the same machine.
get_target_property(CRUTCHGAIT_CPPAD_INCLUDE_HINT crutchgait::cppad INTERFACE_INCLUDE_DIRECTORIES)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/crutchgaitConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/crutchgaitConfig.cmake INSTALL_DESTINATION ${CRUTCHGAIT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/crutchgaitConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/crutchgaitConfig.cmake ${PROJECT_BINARY_DIR}/crutchgaitConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/crutchgaitDependencies.cmake ${PROJECT_SOURCE_DIR}/cmake/find_cppad.py
        DESTINATION ${CRUTCHGAIT_INSTALL_CMAKEDIR} COMPONENT development)
