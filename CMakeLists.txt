cmake_minimum_required(VERSION 3.25)
project(kneering VERSION 0.2.0 DESCRIPTION "Bio-joint knee and compliant ring sensor" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every multiply and add rounded on its own, also in the solver's AVX-512
# copy (AVX-512F has fused multiply-adds, and compilers contract by default):
# the lanes give the double code's numbers bit for bit (docs/SOLVER.md
# "Integrations in lanes"). Without FMA in the target this changes nothing.
add_compile_options(-ffp-contract=off)
add_link_options(-ffp-contract=off)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KNEERING_BUILD_APPS "Build kneering-cli (with the OSMesa renderer) and the scene" ON)
option(KNEERING_BUILD_GUI "Build the Qt 6 desktop application" ON)
option(KNEERING_BUILD_TESTS "Build the GoogleTest suite" ON)
option(KNEERING_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(KNEERING_SANITIZE "Build with AddressSanitizer and UBSan (core and its tests only)" OFF)
option(KNEERING_BUILD_FUZZ "Build the libFuzzer harnesses of every input parser (clang only, tests/fuzz)" OFF)
if(KNEERING_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KNEERING_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Everything the harnesses link is instrumented for coverage and checked.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# ccache (scripts/install-deps.sh installs it) makes rebuilds in fresh build
# directories cheap; the build works without it.
find_program(KNEERING_CCACHE ccache)
if(KNEERING_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${KNEERING_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${KNEERING_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KneeringWarnings)

# Dependencies, in dependency order: core needs Eigen only.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
if(KNEERING_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor CommonTransforms FiltersCore FiltersSources
    FiltersGeneral FiltersModeling RenderingCore RenderingOpenGL2 RenderingFreeType
    RenderingAnnotation RenderingContext2D RenderingContextOpenGL2 ChartsCore
    ViewsContext2D InteractionStyle InteractionWidgets IOImage ImagingCore IOOggTheora
    IOGeometry IOXML)  # export: vtkSTLWriter, vtkXMLPolyDataWriter
  find_library(OSMESA_LIBRARY OSMesa REQUIRED)
endif()
# The Python module (python/, docs/PYTHON.md): ON when pybind11 and the
# system's Python 3 (with NumPy) are found; it needs the CLI library.
if(KNEERING_BUILD_APPS)
  include(KneeringPython)
endif()
if(KNEERING_BUILD_APPS AND KNEERING_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL Concurrent Test)
endif()
if(KNEERING_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(KNEERING_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(ui)  # ui/state always (Qt-free, its tests run under ASan); the scene and widgets with the apps
if(KNEERING_BUILD_APPS)
  add_subdirectory(app)
endif()
if(KNEERING_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(KNEERING_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(KNEERING_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(KNEERING_BUILD_APPS)
  include(KneeringPackaging)
endif()
if(KNEERING_BUILD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

message(STATUS "kneering ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, apps ${KNEERING_BUILD_APPS}, "
               "GUI ${KNEERING_BUILD_GUI}, tests ${KNEERING_BUILD_TESTS}, bench ${KNEERING_BUILD_BENCH}, "
               "sanitize ${KNEERING_SANITIZE}, python ${KNEERING_BUILD_PYTHON}")
