# Scoring only: tracks in, metrics out.
swarmtrack_core_library(evaluation
  SOURCES evaluation.cc review_scoring.cc
  DEPS swarmtrack_tracks swarmtrack_assignment swarmtrack_geometry swarmtrack_io Eigen3::Eigen)

swarmtrack_add_test(evaluation_test.cc LIBS swarmtrack_evaluation)
swarmtrack_add_test(review_scoring_test.cc LIBS swarmtrack_evaluation)
