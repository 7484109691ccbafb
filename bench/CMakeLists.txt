# Each bench/<name>_benchmark.cc is one Google Benchmark program, built as
# bench_<name>. Benchmarks are never run by ./test; see docs/benchmarks.md.
file(GLOB SWARMTRACK_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cc)
# The GUI benchmark needs the widgets and an X server; it gets its own target below.
list(FILTER SWARMTRACK_BENCHMARKS EXCLUDE REGEX "/gui_benchmark\\.cc$")
foreach(source IN LISTS SWARMTRACK_BENCHMARKS)
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_benchmark$" "" name ${name})
  add_executable(bench_${name} ${source})
  swarmtrack_set_compile_options(bench_${name})
  target_link_libraries(bench_${name} PRIVATE SwarmTrack::core benchmark::benchmark)
endforeach()

# GUI frame rates (issue 7); run under xvfb-run, see docs/benchmarks.md "GUI".
if(SWARMTRACK_BUILD_GUI)
  add_executable(bench_gui gui_benchmark.cc)
  swarmtrack_set_compile_options(bench_gui)
  target_link_libraries(bench_gui PRIVATE SwarmTrack::widgets Qt6::Test benchmark::benchmark)
  vtk_module_autoinit(TARGETS bench_gui MODULES ${VTK_LIBRARIES})
endif()

# Edit latency in the main window (issue 8); run under xvfb-run, see
# docs/benchmarks.md "Track edits".
if(SWARMTRACK_BUILD_GUI)
  add_executable(bench_gui_edits gui/edits_benchmark.cc)
  swarmtrack_set_compile_options(bench_gui_edits)
  target_link_libraries(bench_gui_edits PRIVATE swarmtrack_app Qt6::Test benchmark::benchmark)
  vtk_module_autoinit(TARGETS bench_gui_edits MODULES ${VTK_LIBRARIES})
endif()

# 10,000 tracks in the main window (issue 11); run under xvfb-run, see
# docs/benchmarks.md "Stress".
if(SWARMTRACK_BUILD_GUI)
  add_executable(bench_gui_stress gui/stress_benchmark.cc)
  swarmtrack_set_compile_options(bench_gui_stress)
  target_link_libraries(bench_gui_stress PRIVATE swarmtrack_app Qt6::Test benchmark::benchmark)
  vtk_module_autoinit(TARGETS bench_gui_stress MODULES ${VTK_LIBRARIES})
endif()

# Encodes rendered frames as MJPEG, H.264 or FFV1 for the encoding table of
# docs/benchmarks.md ("Detection on compressed video"); not a benchmark.
add_executable(encode_frames encode_frames.cc)
swarmtrack_set_compile_options(encode_frames)
target_link_libraries(encode_frames PRIVATE SwarmTrack::core)
