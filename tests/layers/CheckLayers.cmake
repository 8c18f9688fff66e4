# The core's layers (core/CMakeLists.txt) as a test: every #include "FOLDER/..." in core/LAYER
# names LAYER itself or a layer below it, and no core file includes a QtGui or QtWidgets header.
# The static libraries already refuse a call upwards at link time; this catches the include that
# compiles only because every layer shares one include directory.
#   cmake -DSOURCE_DIR=<repository> -P CheckLayers.cmake
cmake_minimum_required(VERSION 3.25)
set(order model geo radar filter policy sim scenario output)
# scenario sits beside sim: neither may include the other.
set(allowed_model model)
set(allowed_geo model geo)
set(allowed_radar model radar)
set(allowed_filter model radar filter)
set(allowed_policy model radar filter policy)
set(allowed_sim model radar filter policy sim)
set(allowed_scenario model scenario)
set(allowed_output model geo radar filter policy sim scenario output)

set(failures "")
foreach(layer IN LISTS order)
  file(GLOB_RECURSE files "${SOURCE_DIR}/core/${layer}/*.h" "${SOURCE_DIR}/core/${layer}/*.cpp")
  foreach(file IN LISTS files)
    file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include")
    file(RELATIVE_PATH shown "${SOURCE_DIR}" "${file}")
    foreach(line IN LISTS includes)
      if(line MATCHES "#[ \t]*include[ \t]*\"([A-Za-z0-9_]+)/")
        set(target "${CMAKE_MATCH_1}")
        if(NOT target IN_LIST allowed_${layer})
          list(APPEND failures "${shown}: includes ${target}/, above the ${layer} layer: ${line}")
        endif()
      elseif(line MATCHES "#[ \t]*include[ \t]*\"")
        list(APPEND failures "${shown}: an include that does not name its folder: ${line}")
      elseif(line MATCHES "<(QtGui|QtWidgets|QWidget|QPainter|QImage|QPixmap|QColor|QFont|QGuiApplication|QApplication)[/>]")
        list(APPEND failures "${shown}: the core must not use QtGui or QtWidgets: ${line}")
      endif()
    endforeach()
  endforeach()
endforeach()

if(failures)
  list(JOIN failures "\n" text)
  message(FATAL_ERROR "${text}")
endif()
message(STATUS "core layers: every include stays within its layer or below")
