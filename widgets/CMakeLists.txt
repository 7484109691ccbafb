set(CMAKE_AUTOMOC ON)

add_library(swarmtrack_widgets STATIC
  vtk_view_widget.cc
  vtk_gl_bridge.cc
  scene_view.cc
  interactive_lod.cc
  document.cc
  document_commands.cc
  track_style.cc
  track_table_model.cc
  track_table_panel.cc
  timeline_panel.cc
  track_display.cc
  point_grid.cc
  image_overlays.cc
  image_view.cc
  stereo_view_panel.cc
  rig_display.cc
  background_task.cc
  file_read_task.cc
  annotated_image_widget.cc
  frame_prefetcher.cc
  gray_image.cc
  options_form.cc
  detection_options_panel.cc
  reconstruction_options_panel.cc
  run_progress_widget.cc
  background_recompute.cc
  review_queue_model.cc
  review_queue_panel.cc
  evaluation_panel.cc
  review_actions.cc
  statistics_panel.cc
  point_edit_tool.cc
  error_text.cc)
add_library(SwarmTrack::widgets ALIAS swarmtrack_widgets)
swarmtrack_set_compile_options(swarmtrack_widgets)
target_link_libraries(swarmtrack_widgets PUBLIC
  SwarmTrack::core
  Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts
  ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS swarmtrack_widgets MODULES ${VTK_LIBRARIES})

swarmtrack_add_test(error_text_test.cc QT LIBS swarmtrack_widgets)
swarmtrack_add_test(file_read_task_test.cc QT LIBS swarmtrack_widgets)
swarmtrack_add_test(options_form_test.cc QT LIBS swarmtrack_widgets)

swarmtrack_add_test(frame_prefetcher_test.cc LIBS swarmtrack_widgets)
swarmtrack_add_test(interactive_lod_test.cc LIBS swarmtrack_widgets)
vtk_module_autoinit(TARGETS widgets_interactive_lod_test MODULES ${VTK_LIBRARIES})
