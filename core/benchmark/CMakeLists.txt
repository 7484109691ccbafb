# The experiments of docs/benchmark-protocol.md: simulate, reconstruct
# through the pipeline, score.
swarmtrack_core_library(benchmark
  SOURCES benchmark_suite.cc
  DEPS swarmtrack_pipeline swarmtrack_evaluation swarmtrack_simulation swarmtrack_io
       nlohmann_json::nlohmann_json)

swarmtrack_add_test(benchmark_suite_test.cc LIBS swarmtrack_benchmark)
swarmtrack_add_test(evaluation_simulated_test.cc LIBS swarmtrack_evaluation swarmtrack_simulation)
