if(NOT SWARMTRACK_BUILD_GUI)
  return()
endif()
set(CMAKE_AUTOMOC ON)

swarmtrack_add_test(main_window_test.cc GL LIBS swarmtrack_app swarmtrack_gui_fixture)
vtk_module_autoinit(TARGETS gui_main_window_test MODULES ${VTK_LIBRARIES})

# The application opens its window and exits cleanly on its own.
swarmtrack_gl_test_command(exit_command $<TARGET_FILE:swarmtrack> --exit-after 1500)
add_test(NAME gui.app_exits_cleanly COMMAND ${exit_command})
set_tests_properties(gui.app_exits_cleanly PROPERTIES
  TIMEOUT 60 RESOURCE_LOCK xserver LABELS gui
  FAIL_REGULAR_EXPRESSION "ERROR: (Address|Leak|Undefined)Sanitizer|runtime error:|QOpenGLWidget: Failed")

# Test data for the GUI tests: helix tracks seen by the protocol rig.
add_library(swarmtrack_gui_fixture STATIC gui_fixture.cc)
swarmtrack_set_compile_options(swarmtrack_gui_fixture)
target_link_libraries(swarmtrack_gui_fixture PUBLIC SwarmTrack::widgets)

swarmtrack_add_test(document_test.cc QT LIBS swarmtrack_gui_fixture)

# The calibration wizard paints with QPainter and Qt Charts only: offscreen.
swarmtrack_add_test(calibration_wizard_test.cc QT LIBS swarmtrack_app swarmtrack_simulation)

swarmtrack_add_test(workspace_test.cc GL LIBS swarmtrack_app swarmtrack_gui_fixture)
vtk_module_autoinit(TARGETS gui_workspace_test MODULES ${VTK_LIBRARIES})

swarmtrack_add_test(review_test.cc GL LIBS swarmtrack_app)
vtk_module_autoinit(TARGETS gui_review_test MODULES ${VTK_LIBRARIES})

swarmtrack_add_test(run_test.cc GL LIBS swarmtrack_app swarmtrack_gui_fixture)
vtk_module_autoinit(TARGETS gui_run_test MODULES ${VTK_LIBRARIES})

swarmtrack_add_test(proofreading_test.cc GL LIBS swarmtrack_app swarmtrack_gui_fixture)
vtk_module_autoinit(TARGETS gui_proofreading_test MODULES ${VTK_LIBRARIES})

swarmtrack_add_test(proofreading_display_test.cc GL LIBS swarmtrack_app swarmtrack_gui_fixture)
vtk_module_autoinit(TARGETS gui_proofreading_display_test MODULES ${VTK_LIBRARIES})

swarmtrack_add_test(project_test.cc GL LIBS swarmtrack_app swarmtrack_gui_fixture)
vtk_module_autoinit(TARGETS gui_project_test MODULES ${VTK_LIBRARIES})
# The recovery test starts the real program.
target_compile_definitions(gui_project_test PRIVATE
  SWARMTRACK_EXECUTABLE="$<TARGET_FILE:swarmtrack>")
add_dependencies(gui_project_test swarmtrack)

# The default window at 1280x800 in each language (issue 22).
swarmtrack_add_test(layout_test.cc GL LIBS swarmtrack_app swarmtrack_gui_fixture)
vtk_module_autoinit(TARGETS gui_layout_test MODULES ${VTK_LIBRARIES})
