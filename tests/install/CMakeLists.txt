# install_tree: `cmake --install` of this build into a scratch prefix, then the installed files
# are checked (CheckInstall.cmake). Cheap: a copy of the programs and a few data files.
add_test(NAME install_tree
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix -DBINDIR=${CMAKE_INSTALL_BINDIR}
                 -DDATADIR=${CMAKE_INSTALL_DATADIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckInstall.cmake)
set_tests_properties(install_tree PROPERTIES TIMEOUT 300)

# The menu entry against the freedesktop specification, where desktop-file-utils is installed.
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
if(DESKTOP_FILE_VALIDATE)
  add_test(NAME desktop_file_valid
           COMMAND ${DESKTOP_FILE_VALIDATE} --warn-kde ${PROJECT_SOURCE_DIR}/resources/msts-studio.desktop)
  # It exits 0 on hints; any output at all is a finding.
  set_tests_properties(desktop_file_valid PROPERTIES FAIL_REGULAR_EXPRESSION ".")
endif()
