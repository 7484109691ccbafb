cmake_minimum_required(VERSION 3.25)

# C is needed: Debian's VTK config calls find_package(MPI COMPONENTS C).
project(SwarmTrack VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Joint stereo matching and tracking of swarms in 3D")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWARMTRACK_BUILD_GUI "Build the Qt6/VTK application and widgets" ON)
option(SWARMTRACK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SWARMTRACK_BUILD_FUZZERS
       "Build the libFuzzer targets in tests/fuzz (clang; instruments everything)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Third-party dependencies, all from Debian 12 packages.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Calibration files are parsed with readers made for untrusted input.
find_package(yaml-cpp 0.7 REQUIRED)
find_package(pugixml 1.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
if(SWARMTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

if(SWARMTRACK_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS
    Core Gui Widgets OpenGL OpenGLWidgets Charts Svg Test LinguistTools)
  find_package(MPI COMPONENTS C)
  # Debian's VTK Qt module is Qt5-only: we host VTK in our own QOpenGLWidget.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    RenderingOpenGL2 RenderingCore RenderingAnnotation RenderingFreeType
    RenderingUI InteractionStyle FiltersSources FiltersCore FiltersGeneral
    CommonCore CommonDataModel CommonColor)
endif()

include(cmake/SwarmTrack.cmake)

if(SWARMTRACK_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SWARMTRACK_BUILD_FUZZERS needs clang (libFuzzer): use the fuzz preset")
  endif()
  # Every library gets coverage and sanitizer instrumentation; only the
  # fuzz targets link libFuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()

add_subdirectory(core)
if(SWARMTRACK_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(tools)
add_subdirectory(tests)
if(SWARMTRACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SWARMTRACK_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

swarmtrack_check_core_is_qt_free()
swarmtrack_check_core_dependencies()
