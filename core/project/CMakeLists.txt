swarmtrack_core_library(project
  SOURCES options_json.cc project.cc rig_fit.cc
  DEPS swarmtrack_io swarmtrack_calibration swarmtrack_tracks swarmtrack_detection
       swarmtrack_reconstruction swarmtrack_pipeline swarmtrack_simulation
       nlohmann_json::nlohmann_json)

swarmtrack_add_test(project_test.cc LIBS swarmtrack_project swarmtrack_simulation)
swarmtrack_add_test(project_kill_test.cc LIBS swarmtrack_project)
swarmtrack_add_test(rig_fit_test.cc LIBS swarmtrack_project)
swarmtrack_add_test(options_table_test.cc LIBS swarmtrack_project)
