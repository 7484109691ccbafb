swarmtrack_core_library(geometry
  SOURCES camera.cc stereo_rig.cc epipolar.cc triangulation.cc projection.cc protocol_rig.cc
  DEPS swarmtrack_io Eigen3::Eigen)

