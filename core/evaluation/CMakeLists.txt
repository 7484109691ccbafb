swarmtrack_core_library(evaluation
  SOURCES evaluation.cc baseline_goa.cc baseline_stereo.cc baseline_rt.cc baseline_tr.cc
          baseline_trs.cc benchmark_suite.cc reconstruction_method.cc
  DEPS swarmtrack_reconstruction swarmtrack_simulation swarmtrack_tracks swarmtrack_assignment
       swarmtrack_geometry swarmtrack_io Eigen3::Eigen nlohmann_json::nlohmann_json)

swarmtrack_add_test(evaluation_test.cc LIBS swarmtrack_evaluation)
swarmtrack_add_test(evaluation_simulated_test.cc LIBS swarmtrack_evaluation swarmtrack_simulation)
swarmtrack_add_test(baselines_test.cc LIBS swarmtrack_evaluation swarmtrack_simulation)
swarmtrack_add_test(benchmark_suite_test.cc LIBS swarmtrack_evaluation)
swarmtrack_add_test(reconstruction_method_test.cc LIBS swarmtrack_evaluation swarmtrack_simulation)
