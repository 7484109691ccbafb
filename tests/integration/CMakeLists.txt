# Tests that cross several core libraries.
swarmtrack_add_test(reader_bounds_test.cc TIMEOUT 600
  LIBS swarmtrack_calibration swarmtrack_project swarmtrack_tracks swarmtrack_io ${OpenCV_LIBS})
