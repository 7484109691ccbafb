swarmtrack_core_library(geometry
  SOURCES camera.cc stereo_rig.cc epipolar.cc triangulation.cc projection.cc protocol_rig.cc
  DEPS swarmtrack_io Eigen3::Eigen)


swarmtrack_add_test(camera_test.cc LIBS swarmtrack_geometry)
swarmtrack_add_test(epipolar_test.cc LIBS swarmtrack_geometry)
swarmtrack_add_test(triangulation_test.cc LIBS swarmtrack_geometry)
swarmtrack_add_test(projection_test.cc LIBS swarmtrack_geometry)
