cmake_minimum_required(VERSION 3.25)
project(bhadyn VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Drillstring and BHA dynamics: critical speeds, statics, forced response, time domain")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BHADYN_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(BHADYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BHADYN_BUILD_TESTS "Build the test suite" ON)
option(BHADYN_BUILD_GUI "Build the render and gui layers (OSMesa, GLFW, Dear ImGui)" ON)
option(BHADYN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; see tools/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BhadynDependencies)
include(BhadynLayer)

# Layers, lowest first. Each is one library target `bhadyn_<layer>` built from src/<layer>/*.cpp
# with public headers in include/bhadyn/<layer>/; a layer links only to the layers below it.
bhadyn_add_layer(model DEPS Eigen3::Eigen)
# OpenMP only inside model/threads.cpp (PRIVATE: -fopenmp is not a flag of the other sources; with
# it Eigen would parallelise its own small dense products, and the barriers of those nested
# thread teams cost more than they give on a loaded machine). Consumers get libgomp at link time.
target_link_libraries(bhadyn_model PRIVATE bhadyn::openmp)
# Signal processing (Welch PSD, peaks) of field data and sensor channels: model and Eigen's FFT.
bhadyn_add_layer(signal DEPS model Eigen3::Eigen)
bhadyn_add_layer(io DEPS model nlohmann_json::nlohmann_json bhadyn::hdf5)
# WITSML 1.4.1.1 import (pugixml) on top of io: it builds a case and writes it through io.
bhadyn_add_layer(witsml DEPS io pugixml::pugixml)
bhadyn_add_layer(analytic DEPS model)
bhadyn_add_layer(fem DEPS model bhadyn::cholmod Eigen3::Eigen bhadyn::spectra)
bhadyn_add_layer(basic DEPS analytic fem)
bhadyn_add_layer(pro DEPS basic fem bhadyn::lapacke)
bhadyn_add_layer(td DEPS pro fem bhadyn::lapacke)
bhadyn_add_layer(study DEPS io signal analytic basic pro td)
# MPI only inside study/distributed.cpp (PRIVATE, like OpenMP in model); consumers get libmpi at
# link time.
if(BHADYN_MPI)
  target_link_libraries(bhadyn_study PRIVATE MPI::MPI_C)
  target_compile_definitions(bhadyn_study PRIVATE BHADYN_HAVE_MPI=1 OMPI_SKIP_MPICXX=1
                                                  MPICH_SKIP_MPICXX=1)
endif()
bhadyn_add_layer(report DEPS io signal analytic basic pro td nlohmann_json::nlohmann_json
                 PkgConfig::CAIRO PkgConfig::NETTLE)
# The BHA in the hole as a triangle-mesh scene, exported through assimp (glb, obj, stl, ply).
bhadyn_add_layer(scene DEPS pro assimp::assimp)
if(BHADYN_BUILD_GUI)
  bhadyn_add_layer(render DEPS study report scene bhadyn::imgui bhadyn::osmesa bhadyn::stb)
  # The case report (`bhadyn report`, the GUI's "Export report"): analyses through study, plots
  # through render, written by report's HTML and PDF writers.
  bhadyn_add_layer(publish DEPS render report study)
  target_compile_definitions(bhadyn_publish PRIVATE BHADYN_VERSION="${PROJECT_VERSION}")
  bhadyn_add_layer(gui DEPS publish render study bhadyn::glfw)
endif()

add_subdirectory(src/app)

if(BHADYN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(BHADYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Tools: CalculiX cross-check with its CTest test (after enable_testing()) and the FE benchmark.
add_subdirectory(tools/ccx)
add_subdirectory(tools/bench)
add_subdirectory(tools/td-speed)
