swarmtrack_core_library(tracks
  SOURCES track_set.cc tracks_csv.cc
  DEPS swarmtrack_io Eigen3::Eigen)

swarmtrack_add_test(track_set_test.cc LIBS swarmtrack_tracks)
swarmtrack_add_test(tracks_csv_test.cc LIBS swarmtrack_tracks)
