cmake_minimum_required(VERSION 3.25)
project(MultistaticTrackingStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(NLopt 2.7 REQUIRED CONFIG)
qt_standard_project_setup()

include(CTest)

# Warnings on and clean, for every target of the project.
add_library(msts_warnings INTERFACE)
target_compile_options(msts_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
