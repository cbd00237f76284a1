# Every dependency is a Debian 12 package (installed by tools/setup-debian.sh). Packages that ship a
# CMake config are found with find_package; the rest get an imported target named bhadyn::<name>.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
# WITSML import: pugixml (Debian 12: libpugixml-dev, ships a CMake config).
find_package(pugixml 1.11 REQUIRED)
find_package(PkgConfig REQUIRED)

# SuiteSparse 5.12 (Debian 12) ships neither a CMake config nor a pkg-config file for CHOLMOD.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(bhadyn::cholmod INTERFACE IMPORTED)
target_include_directories(bhadyn::cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(bhadyn::cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})

find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
add_library(bhadyn::spectra INTERFACE IMPORTED)
target_include_directories(bhadyn::spectra INTERFACE ${SPECTRA_INCLUDE_DIR})

# assimp (Debian 12: libassimp-dev, ships a CMake config): the 3D scene export of the scene layer,
# which builds without the GUI.
find_package(assimp REQUIRED)

# The report (report/document.hpp): cairo's PDF surface draws the PDF (Debian 12: libcairo2-dev);
# nettle (nettle-dev) gives the SHA-256 of the case file on the cover and the base64 of the HTML's
# inline images. Used by the report layer only.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)

if(BHADYN_BUILD_GUI)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
  add_library(bhadyn::osmesa INTERFACE IMPORTED)
  target_link_libraries(bhadyn::osmesa INTERFACE PkgConfig::OSMESA)
  add_library(bhadyn::glfw INTERFACE IMPORTED)
  # OSMesa before libOpenGL: when GLVND's libOpenGL comes first, gl* calls of the headless
  # renderer go to a dispatch without a current context and PNGs are silently black
  # (tests/gui/link_order_probe.cpp). Mesa's OSMesa entry points dispatch through the shared
  # glapi, so the GLX window works with this order too (tested under Xvfb).
  target_link_libraries(bhadyn::glfw INTERFACE PkgConfig::OSMESA PkgConfig::GLFW OpenGL::GL OpenGL::GLX)
  add_library(bhadyn::imgui INTERFACE IMPORTED)
  target_link_libraries(bhadyn::imgui INTERFACE PkgConfig::IMGUI)
  add_library(bhadyn::stb INTERFACE IMPORTED)
  target_link_libraries(bhadyn::stb INTERFACE PkgConfig::STB)
endif()

if(BHADYN_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# LAPACK through LAPACKE (Debian 12: liblapacke-dev, which pulls liblapack and libblas): the
# forced solver's complex banded LU (zgbtrf / zgbtrs). Used by the pro layer only.
find_path(LAPACKE_INCLUDE_DIR lapacke.h REQUIRED)
find_library(LAPACKE_LIBRARY lapacke REQUIRED)
find_library(LAPACK_LIBRARY lapack REQUIRED)
find_library(BLAS_LIBRARY blas REQUIRED)
add_library(bhadyn::lapacke INTERFACE IMPORTED)
target_include_directories(bhadyn::lapacke INTERFACE ${LAPACKE_INCLUDE_DIR})
target_link_libraries(bhadyn::lapacke INTERFACE ${LAPACKE_LIBRARY} ${LAPACK_LIBRARY} ${BLAS_LIBRARY})

# HDF5 (Debian 12: libhdf5-dev, the serial library): the time-domain state and sensor history of
# `bhadyn simulate` (io/hdf5_file.hpp). Used by the io layer only.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(bhadyn::hdf5 INTERFACE IMPORTED)
target_include_directories(bhadyn::hdf5 INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(bhadyn::hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(bhadyn::hdf5 INTERFACE ${HDF5_C_DEFINITIONS})

# Threads on one machine (model/threads.hpp): OpenMP, gcc's libgomp (no package beyond the
# compiler). Without it (a compiler without OpenMP) the same tasks run on one thread.
find_package(OpenMP COMPONENTS CXX)
add_library(bhadyn::openmp INTERFACE IMPORTED)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bhadyn::openmp INTERFACE OpenMP::OpenMP_CXX)
endif()

# Across machines (study/distributed.hpp): MPI, OpenMPI from Debian (libopenmpi-dev, openmpi-bin),
# the engine behind `mpirun -np N bhadyn sweep ...`. On by default when MPI is found; only
# src/study/distributed.cpp includes mpi.h (PRIVATE to the study layer). The C API only: the
# deprecated C++ bindings stay out (OMPI_SKIP_MPICXX).
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  set(bhadyn_mpi_default ON)
else()
  set(bhadyn_mpi_default OFF)
endif()
option(BHADYN_MPI "Distributed design sweeps over MPI (mpirun -np N bhadyn sweep)"
       ${bhadyn_mpi_default})
if(BHADYN_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "BHADYN_MPI=ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
endif()
