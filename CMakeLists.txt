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
# Debian's libgeographiclib-dev ships a find module, not a package configuration.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED) # 2.1 in Debian 12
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

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer, in its own build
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

# Installing and packaging (README "Install"). The programs install from app/; here the freedesktop
# files (the menu entry and its icon) and the example scenarios.
include(GNUInstallDirs)
install(FILES resources/msts-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/icons/msts-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
file(GLOB MSTS_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.msts.json)
install(FILES ${MSTS_SCENARIO_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/msts/scenarios)

# `cpack -G DEB` in the build folder: a .deb for Debian 12 that installs under /usr. The
# dependencies are what dpkg-shlibdeps reports for the installed msts and msts-studio (the X11
# platform plugin is in libqt6gui6, the SVG icon engine in libqt6svg6; NLopt is its C library),
# declared here so that making the package needs no dpkg-dev.
set(CPACK_PACKAGE_NAME msts)
set(CPACK_PACKAGE_VENDOR "MSTS")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Multistatic Tracking Studio: UAV headings for multistatic radar tracking")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "MSTS maintainers <maintainers@users.noreply.multistatictracking.example>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Plans how a team of UAVs, the receivers of a multistatic radar, should
fly to track a moving target: an extended Kalman filter fuses their delay
and Doppler measurements and a policy (ECM, MII, MIA, random, fixed) picks
each UAV's turn-rate-limited heading every step.

msts-studio is the desktop app (map, live tracks, errors, policy
comparison); msts is the command line for runs, Monte Carlo studies, the
paper's figures, benchmarks and scenario validation. Example scenarios
are in /usr/share/msts/scenarios.")
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6 (>= 2.35), libgcc-s1 (>= 4.0), libstdc++6 (>= 12), libqt6core6 (>= 6.4.0), libqt6gui6 (>= 6.4.0), libqt6widgets6 (>= 6.4.0), libqt6charts6 (>= 6.4.0), libqt6svg6 (>= 6.4.0), libqt6concurrent6 (>= 6.4.0), libnlopt0 (>= 2.7.0)")
include(CPack)
