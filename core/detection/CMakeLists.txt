swarmtrack_core_library(detection
  SOURCES blob_detector.cc detection_controller.cc synthetic_blobs.cc
  DEPS swarmtrack_io ${OpenCV_LIBS} TBB::tbb)

swarmtrack_add_test(blob_detector_test.cc LIBS swarmtrack_detection)
swarmtrack_add_test(detection_controller_test.cc LIBS swarmtrack_detection)
swarmtrack_add_test(simulated_frames_test.cc LIBS swarmtrack_detection swarmtrack_simulation)
swarmtrack_add_test(encoded_video_test.cc LIBS swarmtrack_detection swarmtrack_simulation)
