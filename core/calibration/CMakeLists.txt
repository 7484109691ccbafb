swarmtrack_core_library(calibration
  SOURCES rig_file_storage.cc rig_io.cc
  DEPS swarmtrack_geometry swarmtrack_io ${OpenCV_LIBS})

swarmtrack_add_test(rig_io_test.cc LIBS swarmtrack_calibration)
