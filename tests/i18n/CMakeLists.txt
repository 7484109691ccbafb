if(NOT SWARMTRACK_BUILD_GUI)
  return()
endif()
set(CMAKE_AUTOMOC ON)
set(SWARMTRACK_TS_FILES
  ${PROJECT_SOURCE_DIR}/translations/swarmtrack_de.ts
  ${PROJECT_SOURCE_DIR}/translations/swarmtrack_en.ts
  ${PROJECT_SOURCE_DIR}/translations/swarmtrack_zh_CN.ts)

# The catalogues against the sources: lupdate runs on temporary copies and
# every missing, unfinished or obsolete entry is printed.
add_executable(ts_check ts_check.cc)
swarmtrack_set_compile_options(ts_check)
target_link_libraries(ts_check PRIVATE Qt6::Core)
target_compile_definitions(ts_check PRIVATE
  SWARMTRACK_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  SWARMTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME i18n.lupdate_check COMMAND ts_check ${SWARMTRACK_TS_FILES})
set_tests_properties(i18n.lupdate_check PROPERTIES TIMEOUT 120 LABELS i18n)

swarmtrack_add_test(language_test.cc GL LIBS swarmtrack_app)
vtk_module_autoinit(TARGETS i18n_language_test MODULES ${VTK_LIBRARIES})

# The application itself: --lang starts it in each language; a name without
# a catalogue is a usage error.
foreach(language de zh_CN)
  swarmtrack_gl_test_command(lang_command $<TARGET_FILE:swarmtrack> --lang ${language}
                             --exit-after 1500)
  add_test(NAME i18n.app_starts_in_${language} COMMAND ${lang_command})
  set_tests_properties(i18n.app_starts_in_${language} PROPERTIES
    TIMEOUT 60 RESOURCE_LOCK xserver LABELS i18n)
endforeach()
add_test(NAME i18n.app_rejects_unknown_language COMMAND swarmtrack --lang xx --exit-after 0)
set_tests_properties(i18n.app_rejects_unknown_language PROPERTIES
  TIMEOUT 60 LABELS i18n ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  PASS_REGULAR_EXPRESSION "--lang expects one of en, de, zh_CN, got 'xx'")
