file(GLOB MSTS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(msts ${MSTS_CLI_SOURCES})
target_link_libraries(msts PRIVATE msts_core msts_warnings)
