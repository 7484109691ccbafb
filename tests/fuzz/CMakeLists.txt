# libFuzzer targets, one per reader of outside data (docs/reliability.md).
# Configured only with SWARMTRACK_BUILD_FUZZERS=ON (preset `fuzz`), which also
# instruments every library with -fsanitize=fuzzer-no-link,address,undefined.
# `swarmtrack_fuzzers` builds them all; ./test --fuzz SECONDS runs them.

add_library(swarmtrack_fuzz_support STATIC fuzz_support.cc)
swarmtrack_set_compile_options(swarmtrack_fuzz_support)
target_link_libraries(swarmtrack_fuzz_support PUBLIC swarmtrack_io)

add_custom_target(swarmtrack_fuzzers)

# swarmtrack_add_fuzzer(<name> LIBS ...): <name>.cc -> executable <name>, and
# a ctest test fuzz.<name> that runs it once over its seed corpus.
function(swarmtrack_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  swarmtrack_set_compile_options(${name})
  target_link_libraries(${name} PRIVATE swarmtrack_fuzz_support ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(swarmtrack_fuzzers ${name})
  add_test(NAME fuzz.${name}
           COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

swarmtrack_add_fuzzer(rig_fuzzer LIBS swarmtrack_calibration)
swarmtrack_add_fuzzer(dlt_coefficients_fuzzer LIBS swarmtrack_calibration)
swarmtrack_add_fuzzer(detections_fuzzer LIBS swarmtrack_io)
swarmtrack_add_fuzzer(tracks_csv_fuzzer LIBS swarmtrack_tracks)
swarmtrack_add_fuzzer(tracks_json_fuzzer LIBS swarmtrack_tracks)
swarmtrack_add_fuzzer(dltdv_fuzzer LIBS swarmtrack_tracks swarmtrack_geometry)
swarmtrack_add_fuzzer(project_fuzzer LIBS swarmtrack_project)
