file(GLOB MSTS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(msts ${MSTS_CLI_SOURCES})
# msts_ui for `msts figures` only, which renders the app's map and charts offscreen; every other
# command runs under a QCoreApplication and needs no display.
target_link_libraries(msts PRIVATE msts_core msts_ui msts_warnings)

file(GLOB MSTS_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.h)
qt_add_executable(msts-studio ${MSTS_STUDIO_SOURCES})
target_link_libraries(msts-studio PRIVATE msts_ui msts_warnings)

qt_add_executable(msts-studio-bench ${CMAKE_CURRENT_SOURCE_DIR}/studio-bench/main.cpp)
target_link_libraries(msts-studio-bench PRIVATE msts_ui msts_warnings)

# `cmake --install` (README "Install"): the two programs, into bin/. The benchmark stays in the build.
include(GNUInstallDirs)
install(TARGETS msts msts-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
