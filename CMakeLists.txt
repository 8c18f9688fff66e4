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

# The whole suite once more under AddressSanitizer and UndefinedBehaviorSanitizer, in its own build
# folder: tests/run-sanitized.sh (which CI runs through the README's test command) configures
# build-asan with this option, builds it and runs ctest there, failing on any report. Every report
# ends the process (-fno-sanitize-recover=all), so a test cannot pass over one. -O1 keeps the build
# and the run fast enough for CI; these flags come after the build type's -O3, so -O1 wins.
option(MSTS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MSTS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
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
