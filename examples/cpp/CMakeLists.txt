# A project outside crutchgait's build tree that uses the installed C++ package:
#   cmake --install <crutchgait build> --prefix <prefix> --component development
#   cmake -S examples/cpp -B <build> -DCMAKE_PREFIX_PATH=<prefix> && cmake --build <build>
#   <build>/min_time_double_integrator
cmake_minimum_required(VERSION 3.20)
project(crutchgait_example LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(crutchgait 0.1 REQUIRED)  # crutchgait::crutchgait brings C++17 and the include directories

add_executable(min_time_double_integrator min_time_double_integrator.cpp)
target_link_libraries(min_time_double_integrator PRIVATE crutchgait::crutchgait)
