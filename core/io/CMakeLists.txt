swarmtrack_core_library(io
  SOURCES error.cc progress.cc csv.cc atomic_file.cc detections.cc process_memory.cc
  DEPS Eigen3::Eigen ${OpenCV_LIBS} TBB::tbb nlohmann_json::nlohmann_json Threads::Threads)
target_sources(swarmtrack_io PRIVATE video_source.cc)

swarmtrack_add_test(csv_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(atomic_file_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(detections_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(video_source_test.cc LIBS swarmtrack_io)
swarmtrack_add_test(process_memory_test.cc LIBS swarmtrack_io)
