# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DPREFIX=... -DBINDIR=bin -DDATADIR=share -P CheckInstall.cmake
# Installs the build into PREFIX (emptied first) and fails, naming the file, unless the programs,
# the menu entry, its icon and every example scenario are where README "Install" says, and the
# installed msts runs and accepts the installed scenarios.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc}):\n${out}")
endif()

set(expected
    ${BINDIR}/msts
    ${BINDIR}/msts-studio
    ${DATADIR}/applications/msts-studio.desktop
    ${DATADIR}/icons/hicolor/scalable/apps/msts-studio.svg)
file(GLOB scenarios RELATIVE ${SOURCE_DIR}/scenarios ${SOURCE_DIR}/scenarios/*.msts.json)
if(NOT scenarios)
  message(FATAL_ERROR "no scenarios found in ${SOURCE_DIR}/scenarios")
endif()
set(installedScenarios)
foreach(s ${scenarios})
  list(APPEND expected ${DATADIR}/msts/scenarios/${s})
  list(APPEND installedScenarios ${PREFIX}/${DATADIR}/msts/scenarios/${s})
endforeach()
foreach(f ${expected})
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
# The installed programs, not the build's: they must start from PREFIX (no build-tree RPATH needed).
foreach(program msts msts-studio)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${PREFIX}/${BINDIR}/${program} --version
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "[0-9]+\\.[0-9]+\\.[0-9]+")
    message(FATAL_ERROR "the installed ${program} --version failed (exit ${rc}):\n${out}")
  endif()
endforeach()
file(READ ${PREFIX}/${DATADIR}/applications/msts-studio.desktop desktop)
if(NOT desktop MATCHES "\nExec=msts-studio" OR NOT desktop MATCHES "\nIcon=msts-studio\n")
  message(FATAL_ERROR "the installed msts-studio.desktop does not start msts-studio with its icon:\n${desktop}")
endif()

# The installed msts reads the installed scenarios.
execute_process(COMMAND ${PREFIX}/${BINDIR}/msts validate ${installedScenarios}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed msts does not validate the installed scenarios (exit ${rc}):\n${out}")
endif()
list(LENGTH expected count)
message(STATUS "installed into ${PREFIX}: ${count} files checked")
