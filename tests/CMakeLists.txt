add_test(NAME core.qt_free
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_core_qt_free.cmake)

# The repo builds, tests and documents itself: no file names the sibling
# folder that test data and format docs used to come from.
find_package(Git QUIET)
add_test(NAME repo.stands_alone
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_repo_stands_alone.cmake)

foreach(folder integration cli gui i18n)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
