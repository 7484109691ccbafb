swarmtrack_core_library(reconstruction
  SOURCES reconstruction_options.cc frame_pairings.cc cost_terms.cc stereo_detection_source.cc
          joint_optimizer.cc local_refiner.cc track_bridger.cc gap_evidence.cc track_smoothing.cc reconstruction_controller.cc
          baseline_goa.cc baseline_stereo.cc baseline_rt.cc baseline_tr.cc baseline_trs.cc
  DEPS swarmtrack_io swarmtrack_geometry swarmtrack_tracks swarmtrack_assignment TBB::tbb
       Eigen3::Eigen)

swarmtrack_add_test(reconstruction_controller_test.cc
  LIBS swarmtrack_reconstruction swarmtrack_simulation swarmtrack_evaluation)
swarmtrack_add_test(cost_terms_test.cc LIBS swarmtrack_reconstruction)
swarmtrack_add_test(reconstruction_options_test.cc LIBS swarmtrack_reconstruction)
swarmtrack_add_test(frame_pairings_test.cc LIBS swarmtrack_reconstruction)
swarmtrack_add_test(local_refiner_test.cc LIBS swarmtrack_reconstruction)
swarmtrack_add_test(track_bridger_test.cc LIBS swarmtrack_reconstruction)
swarmtrack_add_test(track_smoothing_test.cc LIBS swarmtrack_reconstruction)
swarmtrack_add_test(baselines_test.cc
  LIBS swarmtrack_reconstruction swarmtrack_simulation swarmtrack_evaluation)
