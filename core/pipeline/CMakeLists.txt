# What the CLI, the GUI and the benchmark run: detection, reconstruction by
# method, range re-runs, checks of a run, and the tracks they stream.
swarmtrack_core_library(pipeline
  SOURCES reconstruction_run.cc run_checks.cc stereo_pipeline.cc
  DEPS swarmtrack_reconstruction swarmtrack_detection swarmtrack_tracks swarmtrack_geometry
       swarmtrack_io)

swarmtrack_add_test(run_checks_test.cc LIBS swarmtrack_pipeline swarmtrack_simulation)
swarmtrack_add_test(reconstruction_run_test.cc LIBS swarmtrack_pipeline swarmtrack_simulation)
swarmtrack_add_test(stereo_pipeline_test.cc LIBS swarmtrack_pipeline swarmtrack_simulation)
