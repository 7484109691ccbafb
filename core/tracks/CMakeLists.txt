swarmtrack_core_library(tracks
  SOURCES track_set.cc tracks_csv.cc track_edits.cc track_selection.cc dltdv_io.cc tracks_json.cc
          track_export.cc review_queue.cc range_rerun.cc reprojection_error.cc
          track_retriangulation.cc
  DEPS swarmtrack_io swarmtrack_geometry Eigen3::Eigen nlohmann_json::nlohmann_json)

swarmtrack_add_test(track_set_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(tracks_csv_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(track_edits_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(track_export_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(review_queue_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(range_rerun_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(track_retriangulation_test.cc LIBS swarmtrack_tracks)
