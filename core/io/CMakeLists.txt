swarmtrack_core_library(io
  SOURCES error.cc progress.cc csv.cc atomic_file.cc detections.cc
  DEPS Eigen3::Eigen ${OpenCV_LIBS} TBB::tbb nlohmann_json::nlohmann_json Threads::Threads)

swarmtrack_add_test(csv_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(detections_test.cc LIBS swarmtrack_io)
