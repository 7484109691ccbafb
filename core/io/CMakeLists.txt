swarmtrack_core_library(io
  SOURCES csv.cc atomic_file.cc detections.cc process_memory.cc video_source.cc
  DEPS swarmtrack_base Eigen3::Eigen ${OpenCV_LIBS} TBB::tbb nlohmann_json::nlohmann_json
       Threads::Threads)

swarmtrack_add_test(csv_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(atomic_file_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(detections_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(video_source_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(process_memory_test.cc LIBS swarmtrack_io)
