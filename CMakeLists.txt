cmake_minimum_required(VERSION 3.25)
project(MultistaticTrackingStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Concurrent Test)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(NLopt 2.7 REQUIRED CONFIG)
qt_standard_project_setup()

include(CTest)

# A separate ThreadSanitizer build of the app's threading (not part of CI):
#   cmake -S . -B build-tsan -G Ninja -DMSTS_TSAN=ON && cmake --build build-tsan
#   TSAN_OPTIONS=suppressions=$PWD/tests/tsan.supp ctest --test-dir build-tsan -R ui_controller
option(MSTS_TSAN "Build with ThreadSanitizer" OFF)
if(MSTS_TSAN)
  add_compile_options(-fsanitize=thread -g -O1)
  add_link_options(-fsanitize=thread)
endif()

# Warnings on and clean, for every target of the project.
add_library(msts_warnings INTERFACE)
target_compile_options(msts_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
