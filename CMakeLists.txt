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

# libFuzzer targets for the scenario parser (tests/fuzz/, README "Fuzzing"), in a build folder of
# their own. libFuzzer needs clang, and every library the targets link must carry the coverage
# instrumentation, so the flags apply to the whole build.
option(MSTS_FUZZ "Build the libFuzzer targets (clang; instruments everything)" OFF)
if(MSTS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MSTS_FUZZ=ON needs clang for libFuzzer, but the C++ compiler is "
            "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a new build folder with "
            "-DCMAKE_CXX_COMPILER=clang++ -DMSTS_FUZZ=ON.")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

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
