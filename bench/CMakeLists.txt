# Each bench/<name>_benchmark.cc is one Google Benchmark program, built as
# bench_<name>. Benchmarks are never run by ./test; see docs/benchmarks.md.
file(GLOB SWARMTRACK_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cc)
foreach(source IN LISTS SWARMTRACK_BENCHMARKS)
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_benchmark$" "" name ${name})
  add_executable(bench_${name} ${source})
  swarmtrack_set_compile_options(bench_${name})
  target_link_libraries(bench_${name} PRIVATE SwarmTrack::core benchmark::benchmark)
endforeach()
