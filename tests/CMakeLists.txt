# One Qt Test executable per tests/**/tst_*.cpp, each registered with CTest.
find_package(Qt6 REQUIRED COMPONENTS Test)
# The folders mirror the sources: tests/policy/ tests core/policy/, tests/ui/ the app, and so on.
file(GLOB_RECURSE MSTS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tst_*.cpp)
foreach(source ${MSTS_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/TestSupport.h)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE msts_core Qt6::Test msts_warnings)
  if(name MATCHES "^tst_ui_")
    target_link_libraries(${name} PRIVATE msts_ui)
  endif()
  target_compile_definitions(${name} PRIVATE
    MSTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MSTS_CLI_PATH="$<TARGET_FILE:msts>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
endforeach()

# Not Qt Tests: the fuzz targets' corpus replay (its sources are not named tst_*.cpp).
add_subdirectory(fuzz)

# `cmake --install` into a folder of the build: the files land where README "Install" says.
add_subdirectory(install)
