# One Qt-free static library per folder, in dependency order.
set(SWARMTRACK_CORE_FOLDERS
  io geometry calibration tracks detection assignment simulation
  reconstruction evaluation project pipeline)
foreach(folder IN LISTS SWARMTRACK_CORE_FOLDERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# Everything core offers, for the app, the widgets and the tests.
add_library(swarmtrack_core INTERFACE)
add_library(SwarmTrack::core ALIAS swarmtrack_core)
foreach(target IN LISTS SWARMTRACK_CORE_TARGETS)
  if(target)
    target_link_libraries(swarmtrack_core INTERFACE ${target})
  endif()
endforeach()
