swarmtrack_core_library(pipeline
  SOURCES run_checks.cc
  DEPS swarmtrack_geometry swarmtrack_io swarmtrack_tracks)

swarmtrack_add_test(run_checks_test.cc LIBS swarmtrack_pipeline swarmtrack_simulation)
