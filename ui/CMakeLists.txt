# The desktop app's widgets, map canvas, charts and simulation controller. Renders to any
# QPaintDevice, so the command line can draw the same figures offscreen.
file(GLOB_RECURSE MSTS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
qt_add_library(msts_ui STATIC ${MSTS_UI_SOURCES})
qt_add_resources(msts_ui "msts_resources"
  PREFIX "/"
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/msts-studio.svg)
qt_add_resources(msts_ui "msts_scenarios"
  PREFIX "/"
  BASE ${PROJECT_SOURCE_DIR}
  FILES ${PROJECT_SOURCE_DIR}/scenarios/paper-2010.msts.json)
target_include_directories(msts_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(msts_ui PUBLIC msts_core Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::Concurrent PRIVATE msts_warnings)
target_precompile_headers(msts_ui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/Precompiled.h)
