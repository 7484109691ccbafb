configure_file(version.h.in ${PROJECT_BINARY_DIR}/app/version.h @ONLY)

# The command line: Qt-free, so batch runs need no display.
file(GLOB SWARMTRACK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
list(FILTER SWARMTRACK_CLI_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(swarmtrack_cli STATIC ${SWARMTRACK_CLI_SOURCES})
swarmtrack_set_compile_options(swarmtrack_cli)
target_link_libraries(swarmtrack_cli PUBLIC SwarmTrack::core)
swarmtrack_add_test(cli/options_args_test.cc LIBS swarmtrack_cli)

if(SWARMTRACK_BUILD_GUI)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  add_library(swarmtrack_app STATIC main_window.cc gui_main.cc resources_init.cc bench_plots.cc
    run_actions.cc
    edit_actions.cc
    language.cc preferences_dialog.cc main_toolbar.cc
    project_actions.cc export_dialog.cc project_options.cc calibration_wizard.cc
    calibration_sources_page.cc calibration_views_page.cc calibration_report_page.cc
    scale_check_dialog.cc
    ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
  swarmtrack_set_compile_options(swarmtrack_app)
  target_link_libraries(swarmtrack_app PUBLIC SwarmTrack::widgets swarmtrack_cli Qt6::Svg Qt6::Charts)
  vtk_module_autoinit(TARGETS swarmtrack_app MODULES ${VTK_LIBRARIES})

  # The catalogues, compiled into the library as :/i18n/swarmtrack_<lang>.qm.
  # `update_translations` refreshes them from every source of app/,
  # widgets/ and tools/ (scripts/update-translations also lists what is
  # unfinished).
  file(GLOB_RECURSE SWARMTRACK_TR_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/*.cc ${PROJECT_SOURCE_DIR}/app/*.h
    ${PROJECT_SOURCE_DIR}/widgets/*.cc ${PROJECT_SOURCE_DIR}/widgets/*.h
    ${PROJECT_SOURCE_DIR}/tools/*.cc ${PROJECT_SOURCE_DIR}/tools/*.h)
  list(FILTER SWARMTRACK_TR_SOURCES EXCLUDE REGEX "_test\\.cc$")
  # The options tables' GUI texts: SWARMTRACK_TR("Options", ...), read as
  # QT_TRANSLATE_NOOP (core stays Qt-free).
  list(APPEND SWARMTRACK_TR_SOURCES ${PROJECT_SOURCE_DIR}/core/project/options_json.cc)
  set(SWARMTRACK_LUPDATE_ALIAS -tr-function-alias QT_TRANSLATE_NOOP+=SWARMTRACK_TR)
  qt_add_translations(swarmtrack_app
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/swarmtrack_de.ts
             ${PROJECT_SOURCE_DIR}/translations/swarmtrack_zh_CN.ts
    SOURCES ${SWARMTRACK_TR_SOURCES}
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
    LUPDATE_OPTIONS -no-obsolete -locations relative ${SWARMTRACK_LUPDATE_ALIAS}
    RESOURCE_PREFIX /i18n)
  # English is the source language: its catalogue holds only the plural
  # forms ("%n track(s)" -> "1 track", "2 tracks").
  set(SWARMTRACK_EN_TS ${PROJECT_SOURCE_DIR}/translations/swarmtrack_en.ts)
  set(SWARMTRACK_EN_QM ${CMAKE_CURRENT_BINARY_DIR}/swarmtrack_en.qm)
  qt_add_lupdate(swarmtrack_app_plurals
    TS_FILES ${SWARMTRACK_EN_TS}
    SOURCES ${SWARMTRACK_TR_SOURCES}
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
    OPTIONS -pluralonly -no-obsolete -locations relative ${SWARMTRACK_LUPDATE_ALIAS})
  add_custom_command(OUTPUT ${SWARMTRACK_EN_QM}
    COMMAND Qt6::lrelease -silent ${SWARMTRACK_EN_TS} -qm ${SWARMTRACK_EN_QM}
    DEPENDS ${SWARMTRACK_EN_TS} Qt6::lrelease VERBATIM)
  qt_add_resources(swarmtrack_app swarmtrack_app_plurals PREFIX /i18n
    BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${SWARMTRACK_EN_QM})

  add_executable(swarmtrack main.cc)
  swarmtrack_set_compile_options(swarmtrack)
  target_link_libraries(swarmtrack PRIVATE swarmtrack_app)
  vtk_module_autoinit(TARGETS swarmtrack MODULES ${VTK_LIBRARIES})
else()
  # A command-line-only build, for core development and headless machines.
  add_executable(swarmtrack main.cc)
  swarmtrack_set_compile_options(swarmtrack)
  target_compile_definitions(swarmtrack PRIVATE SWARMTRACK_WITHOUT_GUI)
  target_link_libraries(swarmtrack PRIVATE swarmtrack_cli)
endif()
include(GNUInstallDirs)
install(TARGETS swarmtrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SWARMTRACK_BUILD_GUI)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/swarmtrack.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/swarmtrack.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
