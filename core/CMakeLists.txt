# The simulation core: model, filter, policies, scenario I/O. QtCore only (JSON, files), no GUI.
file(GLOB MSTS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(msts_core STATIC ${MSTS_CORE_SOURCES})
target_include_directories(msts_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(msts_core PUBLIC MSTS_VERSION="${PROJECT_VERSION}")
target_link_libraries(msts_core PUBLIC Qt6::Core Eigen3::Eigen PRIVATE NLopt::nlopt msts_warnings)
