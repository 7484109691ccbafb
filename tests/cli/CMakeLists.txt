# Command-line tests: they run the real swarmtrack executable (see
# cli_test_support.h for the shared runner).
function(swarmtrack_add_cli_test source)
  cmake_parse_arguments(CLI "" "TIMEOUT" "LIBS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  set(timeout_args)
  if(CLI_TIMEOUT)
    set(timeout_args TIMEOUT ${CLI_TIMEOUT})
  endif()
  swarmtrack_add_test(${source} EXTRA_SOURCES cli_test_support.cc LIBS ${CLI_LIBS} ${timeout_args})
  target_compile_definitions(cli_${name} PRIVATE SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
  add_dependencies(cli_${name} swarmtrack)
endfunction()

swarmtrack_add_cli_test(simulate_command_test.cc
  LIBS swarmtrack_tracks swarmtrack_io ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
swarmtrack_add_cli_test(evaluate_command_test.cc LIBS nlohmann_json::nlohmann_json)
swarmtrack_add_cli_test(review_command_test.cc)
swarmtrack_add_cli_test(detect_command_test.cc LIBS swarmtrack_detection swarmtrack_io)
swarmtrack_add_cli_test(reconstruct_command_test.cc
  LIBS swarmtrack_simulation swarmtrack_calibration swarmtrack_tracks swarmtrack_io)
swarmtrack_add_cli_test(export_command_test.cc
  LIBS swarmtrack_calibration swarmtrack_tracks swarmtrack_geometry swarmtrack_io)
swarmtrack_add_cli_test(calibrate_command_test.cc
  LIBS swarmtrack_calibration ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
swarmtrack_add_cli_test(bench_command_test.cc LIBS ${OpenCV_LIBS} TIMEOUT 300)
target_compile_definitions(cli_bench_command_test PRIVATE
  $<$<BOOL:${SWARMTRACK_BUILD_GUI}>:SWARMTRACK_BENCH_PLOTS>)
swarmtrack_add_cli_test(demo_command_test.cc TIMEOUT 300)
swarmtrack_add_cli_test(fault_injection_test.cc
  LIBS swarmtrack_simulation swarmtrack_calibration swarmtrack_detection swarmtrack_tracks
       swarmtrack_io ${OpenCV_LIBS})
swarmtrack_add_cli_test(project_command_test.cc
  LIBS swarmtrack_project swarmtrack_simulation swarmtrack_calibration swarmtrack_tracks swarmtrack_io)
