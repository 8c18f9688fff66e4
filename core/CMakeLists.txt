# The simulation core, one static library per layer; each links only the layers below it, so a
# lower layer cannot include a higher one. QtCore only (JSON, files), no GUI.
#   model     geometry, scenario types, random streams
#   geo       the plane on the Earth: the geodetic origin's projection (GeographicLib)
#   radar     radar equation and CRB, delay/Doppler channels
#   filter    EKF, PCRLB
#   policy    the heading policies, their context, objectives, registry and solvers
#   sim       the simulation loop, step records, run summary, Monte Carlo and its statistics
#   scenario  scenario files: read, validate, override, write
#   output    run and Monte Carlo folders, merge, CSV rows, atomic folders
function(msts_layer name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h)
  add_library(msts_${name} STATIC ${sources})
  target_include_directories(msts_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(msts_${name} PUBLIC ${ARGN} PRIVATE msts_warnings)
endfunction()

msts_layer(model Qt6::Core Eigen3::Eigen)
target_compile_definitions(msts_model PUBLIC MSTS_VERSION="${PROJECT_VERSION}")
msts_layer(geo msts_model)
target_link_libraries(msts_geo PRIVATE ${GeographicLib_LIBRARIES})
msts_layer(radar msts_model)
msts_layer(filter msts_radar)
msts_layer(policy msts_filter)
target_link_libraries(msts_policy PRIVATE NLopt::nlopt)
msts_layer(sim msts_policy)
msts_layer(scenario msts_model)
msts_layer(output msts_sim msts_scenario msts_geo)

# Everything above, for the executables, the app and the tests.
add_library(msts_core INTERFACE)
target_link_libraries(msts_core INTERFACE msts_output)
