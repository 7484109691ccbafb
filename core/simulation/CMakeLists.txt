swarmtrack_core_library(simulation
  SOURCES random.cc simulator.cc renderer.cc simulation_folder.cc demo_dataset.cc board_images.cc
  DEPS swarmtrack_geometry swarmtrack_calibration swarmtrack_tracks swarmtrack_io
       Eigen3::Eigen ${OpenCV_LIBS} TBB::tbb nlohmann_json::nlohmann_json)
target_compile_definitions(swarmtrack_simulation PRIVATE SWARMTRACK_VERSION="${PROJECT_VERSION}")

swarmtrack_add_test(random_test.cc LIBS swarmtrack_simulation)
swarmtrack_add_test(simulator_test.cc LIBS swarmtrack_simulation)
swarmtrack_add_test(renderer_test.cc LIBS swarmtrack_simulation)
swarmtrack_add_test(simulation_folder_test.cc LIBS swarmtrack_simulation)
swarmtrack_add_test(demo_dataset_test.cc LIBS swarmtrack_simulation)
