set(CMAKE_AUTOMOC ON)

add_library(swarmtrack_widgets STATIC
  # The Document (data, undo stack, selection) and what every view shares.
  document/document.cc
  document/document_commands.cc
  document/error_text.cc
  document/track_style.cc
  # Work off the GUI thread: runs, file reads, recomputations, frame prefetch.
  tasks/background_recompute.cc
  tasks/background_task.cc
  tasks/file_read_task.cc
  tasks/frame_prefetcher.cc
  # The synced image views and what they draw and edit.
  image_views/annotated_image_widget.cc
  image_views/gray_image.cc
  image_views/image_overlays.cc
  image_views/image_view.cc
  image_views/point_edit_tool.cc
  image_views/point_grid.cc
  image_views/stereo_view_panel.cc
  # The VTK 3D view and its display adapters.
  scene/interactive_lod.cc
  scene/rig_display.cc
  scene/scene_view.cc
  scene/track_display.cc
  scene/vtk_gl_bridge.cc
  scene/vtk_view_widget.cc
  # Docks and panels: options, run progress, tables, timeline, review, evaluation.
  panels/detection_options_panel.cc
  panels/evaluation_panel.cc
  panels/options_form.cc
  panels/reconstruction_options_panel.cc
  panels/review_actions.cc
  panels/review_queue_model.cc
  panels/review_queue_panel.cc
  panels/run_progress_widget.cc
  panels/statistics_panel.cc
  panels/timeline_panel.cc
  panels/track_table_model.cc
  panels/track_table_panel.cc)
add_library(SwarmTrack::widgets ALIAS swarmtrack_widgets)
swarmtrack_set_compile_options(swarmtrack_widgets)
target_link_libraries(swarmtrack_widgets PUBLIC
  SwarmTrack::core
  Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts
  ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS swarmtrack_widgets MODULES ${VTK_LIBRARIES})

swarmtrack_add_test(document/error_text_test.cc QT LIBS swarmtrack_widgets)
swarmtrack_add_test(tasks/file_read_task_test.cc QT LIBS swarmtrack_widgets)
swarmtrack_add_test(panels/options_form_test.cc QT LIBS swarmtrack_widgets)

swarmtrack_add_test(tasks/frame_prefetcher_test.cc LIBS swarmtrack_widgets)
swarmtrack_add_test(scene/interactive_lod_test.cc LIBS swarmtrack_widgets)
vtk_module_autoinit(TARGETS widgets_interactive_lod_test MODULES ${VTK_LIBRARIES})
