swarmtrack_core_library(calibration
  SOURCES storage_tree.cc rig_file_storage.cc rig_io.cc board.cc stereo_calibration.cc
  DEPS swarmtrack_geometry swarmtrack_io ${OpenCV_LIBS} TBB::tbb nlohmann_json::nlohmann_json
       yaml-cpp pugixml::pugixml)

swarmtrack_add_test(rig_io_test.cc LIBS swarmtrack_calibration)
swarmtrack_add_test(stereo_calibration_test.cc LIBS swarmtrack_calibration swarmtrack_simulation)
swarmtrack_add_test(storage_tree_test.cc LIBS swarmtrack_calibration)
