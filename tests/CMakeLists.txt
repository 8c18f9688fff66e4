# One Qt Test executable per tests/**/tst_*.cpp, each registered with CTest.
find_package(Qt6 REQUIRED COMPONENTS Test)
# The folders mirror the sources: tests/policy/ tests core/policy/, tests/ui/ the app, and so on.
file(GLOB_RECURSE MSTS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tst_*.cpp)
foreach(source ${MSTS_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/TestSupport.h)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The test code itself at -O1 whatever the build type: it only drives and checks the libraries
  # (compiled as the build type says), and at -O3 its Eigen-heavy checks took half the build.
  target_compile_options(${name} PRIVATE -O1)
  # In the sanitized build (CI's) the test drivers need no debug information of their own (the
  # reports name their functions all the same). They stay under AddressSanitizer: Eigen's inline
  # allocation differs under it, and mixing instrumented and plain code freed memory wrongly. They
  # leave UndefinedBehaviorSanitizer to the libraries they test (which keep it): its checks of the
  # drivers' own Eigen-heavy code took 40% of their compile time and cover no product code.
  if(MSTS_SANITIZE)
    target_compile_options(${name} PRIVATE -g0 -fno-sanitize=undefined)
  endif()
  target_link_libraries(${name} PRIVATE msts_core Qt6::Test msts_warnings)
  if(name MATCHES "^tst_ui_")
    target_link_libraries(${name} PRIVATE msts_ui)
  endif()
  target_compile_definitions(${name} PRIVATE
    MSTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MSTS_CLI_PATH="$<TARGET_FILE:msts>")
  # Precompiled headers, built by the first test of each kind and reused by the others.
  if(name MATCHES "^tst_ui_")
    set(kind UiTests)
  else()
    set(kind CoreTests)
  endif()
  if(NOT DEFINED pch_host_${kind})
    target_precompile_headers(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pch/${kind}.h)
    set(pch_host_${kind} ${name})
  else()
    target_precompile_headers(${name} REUSE_FROM ${pch_host_${kind}})
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
endforeach()

# The core's layering, checked from the sources.
add_test(NAME core_layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/CheckLayers.cmake)

# Every relative link of the README and of docs/ resolves inside the repository
# (check_markdown_links.cmake); and the check itself finds each kind of broken link in a fixture.
file(GLOB MSTS_DOC_PAGES RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
list(PREPEND MSTS_DOC_PAGES README.md)
list(JOIN MSTS_DOC_PAGES "," MSTS_DOC_PAGES)
add_test(NAME readme_links
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DFILES=${MSTS_DOC_PAGES}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_markdown_links.cmake)
add_test(NAME readme_links_detects_broken
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/markdown_links -DFILES=links.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_markdown_links.cmake)
# Passes only if all four broken links of the fixture are reported and the check fails.
set_tests_properties(readme_links_detects_broken PROPERTIES
  PASS_REGULAR_EXPRESSION "links.md:12: 'does-not-exist.md' does not exist.*links.md:12: '../../outside-the-fixture.md' points outside the repository.*links.md:13: '/etc/hostname' is an absolute path.*links.md:16: 'missing-reference.md' does not exist.*4 broken link")

# msts-studio answers --help and --version without a display (over ssh, in scripts).
add_test(NAME studio_help_without_display
  COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM $<TARGET_FILE:msts-studio> --help)
set_tests_properties(studio_help_without_display PROPERTIES PASS_REGULAR_EXPRESSION "Usage: .*msts-studio.*--run")
add_test(NAME studio_bench_help_without_display
  COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM $<TARGET_FILE:msts-studio-bench> --help)
set_tests_properties(studio_bench_help_without_display PROPERTIES PASS_REGULAR_EXPRESSION "Usage: .*msts-studio-bench.*--steps")

# Not Qt Tests: the fuzz targets' corpus replay (its sources are not named tst_*.cpp).
add_subdirectory(fuzz)

# `cmake --install` into a folder of the build: the files land where README "Install" says.
add_subdirectory(install)
