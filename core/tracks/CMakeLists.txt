swarmtrack_core_library(tracks
  SOURCES track_set.cc tracks_csv.cc track_edits.cc
  DEPS swarmtrack_io swarmtrack_geometry Eigen3::Eigen)

swarmtrack_add_test(track_set_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(tracks_csv_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(track_edits_test.cc LIBS swarmtrack_tracks)
