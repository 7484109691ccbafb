# One Qt-free static library per folder, in dependency order.
#
# The layers: swarmtrack_core_layer(<name> ...) lists every core library that
# core/<name> may include or link, directly or through another. The configure
# step fails on anything else (swarmtrack_check_core_dependencies);
# docs/architecture.md explains the layers.
swarmtrack_core_layer(base)
swarmtrack_core_layer(io base)
swarmtrack_core_layer(geometry base io)
swarmtrack_core_layer(assignment base io)
swarmtrack_core_layer(calibration base io geometry)
swarmtrack_core_layer(tracks base io geometry)
swarmtrack_core_layer(detection base io geometry)
swarmtrack_core_layer(simulation base io geometry calibration tracks)
swarmtrack_core_layer(reconstruction base io geometry tracks assignment)
swarmtrack_core_layer(evaluation base io geometry tracks assignment)
swarmtrack_core_layer(pipeline
    base io geometry tracks assignment detection reconstruction)
swarmtrack_core_layer(project
    base io geometry calibration tracks assignment detection simulation reconstruction pipeline)
swarmtrack_core_layer(benchmark
    base io geometry calibration tracks assignment detection reconstruction pipeline
    evaluation simulation)

set(SWARMTRACK_CORE_FOLDERS
  base io geometry assignment calibration tracks detection simulation
  reconstruction evaluation pipeline project benchmark)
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
