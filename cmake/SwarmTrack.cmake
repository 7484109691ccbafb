# Build helpers shared by every folder.

set(SWARMTRACK_WARNING_FLAGS -Wall -Wextra -Wpedantic)
set(SWARMTRACK_CORE_TARGETS "" CACHE INTERNAL "All core library targets")
set(SWARMTRACK_CORE_TESTS "" CACHE INTERNAL "Core tests, for swarmtrack_check_core_dependencies")

# Flags for our own code. Third-party headers come from imported targets and
# are therefore treated as system headers, so their warnings stay out.
function(swarmtrack_set_compile_options target)
  target_compile_options(${target} PRIVATE ${SWARMTRACK_WARNING_FLAGS})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}>)
  # Debug builds keep the standard library's bounds checks on.
  target_compile_definitions(${target} PUBLIC $<$<CONFIG:Debug>:_GLIBCXX_ASSERTIONS>)
endfunction()

# swarmtrack_core_library(<name> SOURCES ... [DEPS ...])
# Builds the static library swarmtrack_<name> (alias SwarmTrack::<name>) for
# core/<name>. Core libraries may depend on each other and on Eigen, OpenCV,
# TBB and nlohmann-json, never on Qt: swarmtrack_check_core_is_qt_free()
# fails the configure step if a Qt target is reachable from one of them.
function(swarmtrack_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target swarmtrack_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(SwarmTrack::${name} ALIAS ${target})
  swarmtrack_set_compile_options(${target})
  target_link_libraries(${target} PUBLIC ${ARG_DEPS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(SWARMTRACK_CORE_TARGETS "${SWARMTRACK_CORE_TARGETS};${target}"
      CACHE INTERNAL "All core library targets")
endfunction()

# swarmtrack_add_test(<source_test.cc> LIBS ... [LABELS ...] [GL] [TIMEOUT s])
# Registers a GoogleTest file that sits beside its sources as the ctest test
# <folder>.<name>, e.g. core/geometry/camera_test.cc -> geometry.camera_test.
# GL tests need an X server with OpenGL: they run under xvfb-run when no
# display is set, one at a time.
function(swarmtrack_add_test source)
  cmake_parse_arguments(ARG "GL;QT" "TIMEOUT" "LIBS;LABELS;EXTRA_SOURCES" ${ARGN})
  get_filename_component(test_name ${source} NAME_WE)
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(target ${folder}_${test_name})
  add_executable(${target} ${source} ${ARG_EXTRA_SOURCES})
  swarmtrack_set_compile_options(${target})
  if(ARG_QT OR ARG_GL)
    target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest Qt6::Test)
  else()
    target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  endif()
  target_compile_definitions(${target} PRIVATE
    SWARMTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMTRACK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  set(command $<TARGET_FILE:${target}>)
  if(ARG_GL)
    swarmtrack_gl_test_command(command ${command})
  endif()
  if(CMAKE_CURRENT_SOURCE_DIR MATCHES "^${PROJECT_SOURCE_DIR}/core/")
    set(SWARMTRACK_CORE_TESTS
        "${SWARMTRACK_CORE_TESTS};${target}|${CMAKE_CURRENT_SOURCE_DIR}/${source}|${folder}"
        CACHE INTERNAL "Core tests, for swarmtrack_check_core_dependencies")
  endif()
  add_test(NAME ${folder}.${test_name} COMMAND ${command}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(timeout 300)
  if(ARG_TIMEOUT)
    set(timeout ${ARG_TIMEOUT})
  endif()
  set_tests_properties(${folder}.${test_name} PROPERTIES
    TIMEOUT ${timeout} LABELS "${folder};${ARG_LABELS}")
  if(ARG_GL)
    set_tests_properties(${folder}.${test_name} PROPERTIES RESOURCE_LOCK xserver)
  elseif(ARG_QT)
    set_tests_properties(${folder}.${test_name} PROPERTIES
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endfunction()

# Wraps a command in xvfb-run when it exists; GL widgets cannot use Qt's
# offscreen platform.
function(swarmtrack_gl_test_command out_var)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    set(${out_var} ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" ${ARGN} PARENT_SCOPE)
  else()
    set(${out_var} ${ARGN} PARENT_SCOPE)
  endif()
endfunction()

# Walks the link graph of every core library and fails on any Qt target.
function(_swarmtrack_collect_links target out_var)
  set(seen ${${out_var}})
  if(NOT TARGET ${target})
    return()
  endif()
  get_target_property(aliased ${target} ALIASED_TARGET)
  if(aliased)
    set(target ${aliased})
  endif()
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(private_links ${target} LINK_LIBRARIES)
    if(private_links)
      list(APPEND links ${private_links})
    endif()
  endif()
  foreach(link IN LISTS links)
    if(link AND NOT link IN_LIST seen AND NOT link MATCHES "^\\$<")
      list(APPEND seen ${link})
      _swarmtrack_collect_links(${link} seen)
    endif()
  endforeach()
  set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

function(swarmtrack_check_core_is_qt_free)
  foreach(target IN LISTS SWARMTRACK_CORE_TARGETS)
    if(NOT target)
      continue()
    endif()
    set(reachable "")
    _swarmtrack_collect_links(${target} reachable)
    foreach(link IN LISTS reachable)
      if(link MATCHES "(^|::|/|lib)Qt[0-9]?" )
        message(FATAL_ERROR
          "Core library ${target} links Qt (${link}); core/ must stay Qt-free.")
      endif()
    endforeach()
  endforeach()
endfunction()

# swarmtrack_core_layer(<name> [<core library> ...]): the core libraries
# core/<name> may use, directly or through another (the whole chain spelled
# out, so a layer reads at a glance).
function(swarmtrack_core_layer name)
  set_property(GLOBAL PROPERTY SWARMTRACK_CORE_USES_${name} "${ARGN}")
endfunction()

# The core libraries a target reaches through its links, as folder names
# (swarmtrack_tracks -> tracks).
function(_swarmtrack_core_folders_reached target out_var)
  set(reachable "")
  _swarmtrack_collect_links(${target} reachable)
  set(folders "")
  foreach(link IN LISTS reachable)
    if(link MATCHES "^(SwarmTrack::|swarmtrack_)([a-z_]+)$"
       AND NOT CMAKE_MATCH_2 STREQUAL "core")
      list(APPEND folders ${CMAKE_MATCH_2})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES folders)
  set(${out_var} ${folders} PARENT_SCOPE)
endfunction()

# Fails when `file` includes a header of a core library outside `allowed`.
function(_swarmtrack_check_core_includes file self allowed what)
  file(STRINGS ${file} lines REGEX "^#include \"core/[a-z_]+/")
  foreach(line IN LISTS lines)
    string(REGEX MATCH "core/([a-z_]+)/" _ "${line}")
    set(used ${CMAKE_MATCH_1})
    if(NOT used STREQUAL self AND NOT used IN_LIST allowed)
      file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${file})
      string(REPLACE ";" " " allowed "${allowed}")
      message(FATAL_ERROR
        "${shown} includes core/${used} (${line}), but ${what} may use only: "
        "${self} ${allowed}. See docs/architecture.md; the layers are "
        "swarmtrack_core_layer() calls in core/CMakeLists.txt.")
    endif()
  endforeach()
endfunction()

# Checks the layers of core/CMakeLists.txt: every core library links and
# includes only the core libraries its swarmtrack_core_layer() lists, and
# every core test includes only what it links.
function(swarmtrack_check_core_dependencies)
  foreach(target IN LISTS SWARMTRACK_CORE_TARGETS)
    if(NOT target)
      continue()
    endif()
    string(REGEX REPLACE "^swarmtrack_" "" name ${target})
    get_property(declared GLOBAL PROPERTY SWARMTRACK_CORE_USES_${name} SET)
    if(NOT declared)
      message(FATAL_ERROR "core/${name} has no swarmtrack_core_layer(${name} ...) in core/CMakeLists.txt")
    endif()
    get_property(allowed GLOBAL PROPERTY SWARMTRACK_CORE_USES_${name})
    _swarmtrack_core_folders_reached(${target} reached)
    foreach(folder IN LISTS reached)
      if(NOT folder IN_LIST allowed)
        string(REPLACE ";" " " allowed "${allowed}")
        message(FATAL_ERROR
          "core/${name} links core/${folder}, but may use only: ${allowed}. "
          "See docs/architecture.md.")
      endif()
    endforeach()
    file(GLOB sources ${PROJECT_SOURCE_DIR}/core/${name}/*.h ${PROJECT_SOURCE_DIR}/core/${name}/*.cc)
    foreach(source IN LISTS sources)
      if(NOT source MATCHES "(_test\\.cc|_test_util\\.h)$")
        _swarmtrack_check_core_includes(${source} ${name} "${allowed}" "core/${name}")
      endif()
    endforeach()
  endforeach()
  foreach(test IN LISTS SWARMTRACK_CORE_TESTS)
    if(NOT test)
      continue()
    endif()
    string(REPLACE "|" ";" parts "${test}")
    list(GET parts 0 target)
    list(GET parts 1 source)
    list(GET parts 2 folder)
    _swarmtrack_core_folders_reached(${target} reached)
    _swarmtrack_check_core_includes(${source} ${folder} "${reached}" "a test that links ${reached}")
  endforeach()
endfunction()
