# Programs for the project's own use, not installed.
if(SWARMTRACK_BUILD_GUI)
  # The documentation's screenshots (docs/images), staged on the demo.
  add_executable(swarmtrack-docshots docshots/docshots_main.cc docshots/proofreading_stage.cc)
  swarmtrack_set_compile_options(swarmtrack-docshots)
  target_link_libraries(swarmtrack-docshots PRIVATE swarmtrack_app)
  vtk_module_autoinit(TARGETS swarmtrack-docshots MODULES ${VTK_LIBRARIES})
endif()

if(SWARMTRACK_BUILD_GUI)
  # The staging works end to end: the demo opens, an identity switch is made
  # and fixed through the Tracks menu, and the PNG is written (exit 0 only then).
  swarmtrack_gl_test_command(docshots_command $<TARGET_FILE:swarmtrack-docshots>
    --open-demo --stage swap-after --frame 47
    --screenshot ${CMAKE_CURRENT_BINARY_DIR}/docshots_test.png)
  add_test(NAME tools.docshots_stages_a_screenshot COMMAND ${docshots_command})
  set_tests_properties(tools.docshots_stages_a_screenshot PROPERTIES
    TIMEOUT 180 RESOURCE_LOCK xserver LABELS gui
    ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/docshots_data"
    FAIL_REGULAR_EXPRESSION "ERROR: (Address|Leak|Undefined)Sanitizer|runtime error:|cannot write")
endif()
