# Command-line tests: they run the real swarmtrack executable.
swarmtrack_add_test(simulate_command_test.cc
  LIBS swarmtrack_tracks swarmtrack_io ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_compile_definitions(cli_simulate_command_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
add_dependencies(cli_simulate_command_test swarmtrack)

swarmtrack_add_test(evaluate_command_test.cc EXTRA_SOURCES cli_test_support.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_evaluate_command_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
add_dependencies(cli_evaluate_command_test swarmtrack)

swarmtrack_add_test(detect_command_test.cc LIBS swarmtrack_detection swarmtrack_io)
target_compile_definitions(cli_detect_command_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
add_dependencies(cli_detect_command_test swarmtrack)

swarmtrack_add_test(reconstruct_command_test.cc EXTRA_SOURCES cli_test_support.cc
  LIBS swarmtrack_simulation swarmtrack_calibration swarmtrack_tracks swarmtrack_io)
target_compile_definitions(cli_reconstruct_command_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
add_dependencies(cli_reconstruct_command_test swarmtrack)

swarmtrack_add_test(export_command_test.cc EXTRA_SOURCES cli_test_support.cc
  LIBS swarmtrack_calibration swarmtrack_tracks swarmtrack_geometry swarmtrack_io)
target_compile_definitions(cli_export_command_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
add_dependencies(cli_export_command_test swarmtrack)

swarmtrack_add_test(bench_command_test.cc LIBS ${OpenCV_LIBS} TIMEOUT 300)
target_compile_definitions(cli_bench_command_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>"
  $<$<BOOL:${SWARMTRACK_BUILD_GUI}>:SWARMTRACK_BENCH_PLOTS>)
add_dependencies(cli_bench_command_test swarmtrack)

swarmtrack_add_test(demo_command_test.cc EXTRA_SOURCES cli_test_support.cc TIMEOUT 300)
target_compile_definitions(cli_demo_command_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
add_dependencies(cli_demo_command_test swarmtrack)
