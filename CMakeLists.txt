cmake_minimum_required(VERSION 3.22)
project(gravelsph VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: this is a long-running numerical code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GRAVELSPH_NATIVE "Tune for the build machine (-march=native)" ON)
option(GRAVELSPH_TESTS "Build the GoogleTest suite" ON)
option(GRAVELSPH_WITH_ISPH "Build the incompressible scheme (isph/, mesh/; needs PETSc, MPI and SuiteSparse)" ON)

# A missing dependency stops configure with the Debian package to install.
macro(gravelsph_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "gravelsph: missing dependency; install it with\n  apt-get install -y ${package}\n(or run scripts/install-deps.sh)")
  endif()
endmacro()

find_package(OpenMP COMPONENTS CXX)
gravelsph_require(OpenMP_CXX_FOUND "g++ (libgomp)")
find_package(fmt QUIET)
gravelsph_require(fmt_FOUND libfmt-dev)
find_package(CLI11 QUIET)
gravelsph_require(CLI11_FOUND libcli11-dev)
find_package(tomlplusplus QUIET)
gravelsph_require(tomlplusplus_FOUND libtomlplusplus-dev)
if(GRAVELSPH_WITH_ISPH)
  # One HDF5 for the project and PETSc: the Open MPI build (PETSc links it; two HDF5s in one process clash).
  set(HDF5_PREFER_PARALLEL TRUE)
endif()
find_package(HDF5 QUIET COMPONENTS C)
gravelsph_require(HDF5_FOUND libhdf5-dev)
if(GRAVELSPH_WITH_ISPH)
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  gravelsph_require(Eigen3_FOUND libeigen3-dev)
  find_package(MPI QUIET COMPONENTS C)
  gravelsph_require(MPI_C_FOUND libopenmpi-dev)
  find_package(PkgConfig QUIET)
  gravelsph_require(PKG_CONFIG_FOUND pkg-config)
  pkg_check_modules(PETSC QUIET IMPORTED_TARGET PETSc)
  gravelsph_require(PETSC_FOUND libpetsc-real-dev)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    set(CHOLMOD_FOUND TRUE)
  endif()
  gravelsph_require(CHOLMOD_FOUND libsuitesparse-dev)
  # UMFPACK (SuiteSparse's unsymmetric LU) for the particle pressure equation; the same Debian package.
  find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
  find_library(UMFPACK_LIBRARY umfpack)
  if(UMFPACK_INCLUDE_DIR AND UMFPACK_LIBRARY)
    set(UMFPACK_FOUND TRUE)
  endif()
  gravelsph_require(UMFPACK_FOUND libsuitesparse-dev)
  find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(GRAVELSPH_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
# -fno-math-errno: sqrt needs no errno check and no library call in the pair loop.
add_compile_options($<$<CONFIG:Release>:-O3> -fno-math-errno)

# One library per layer, so that the linker keeps the layers apart: the shared layer knows no scheme,
# a scheme knows only the shared layer (and ISPH its mesh), the case layer (src/case) is the one place
# that lists the schemes and fixes (src/case/styles.cpp), and the analysis of run folders and the
# studies read runs through it.
file(GLOB_RECURSE GRAVELSPH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER GRAVELSPH_CORE_SOURCES EXCLUDE REGEX ".*/src/(cli|case|analysis|study)/.*")
add_library(gravelsph_core STATIC ${GRAVELSPH_CORE_SOURCES})
target_include_directories(gravelsph_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_link_libraries(gravelsph_core PUBLIC OpenMP::OpenMP_CXX fmt::fmt tomlplusplus::tomlplusplus hdf5::hdf5)
if(GRAVELSPH_WITH_ISPH)  # PETSc's HDF5 is the Open MPI build, whose headers include mpi.h
  target_link_libraries(gravelsph_core PUBLIC MPI::MPI_C)
endif()
target_compile_definitions(gravelsph_core PUBLIC GRAVELSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 GRAVELSPH_VERSION="${PROJECT_VERSION}")

include(cmake/commit.cmake)  # the commit the program names in its outputs (src/io/program_version.cpp)

file(GLOB GRAVELSPH_WCSPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wcsph/*.cpp)
add_library(gravelsph_wcsph STATIC ${GRAVELSPH_WCSPH_SOURCES})
target_link_libraries(gravelsph_wcsph PUBLIC gravelsph_core)

if(GRAVELSPH_WITH_ISPH)
  file(GLOB GRAVELSPH_MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/mesh/*.cpp)
  add_library(gravelsph_mesh STATIC ${GRAVELSPH_MESH_SOURCES})
  target_include_directories(gravelsph_mesh PUBLIC ${CMAKE_SOURCE_DIR})
  target_include_directories(gravelsph_mesh SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(gravelsph_mesh PUBLIC OpenMP::OpenMP_CXX fmt::fmt Eigen3::Eigen MPI::MPI_C PkgConfig::PETSC
                                              ${CHOLMOD_LIBRARY})

  file(GLOB GRAVELSPH_ISPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/isph/*.cpp)
  add_library(gravelsph_isph STATIC ${GRAVELSPH_ISPH_SOURCES})
  target_include_directories(gravelsph_isph SYSTEM PUBLIC ${UMFPACK_INCLUDE_DIR})
  target_link_libraries(gravelsph_isph PUBLIC gravelsph_core gravelsph_mesh ${UMFPACK_LIBRARY})
endif()

file(GLOB GRAVELSPH_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/case/*.cpp)
add_library(gravelsph_case STATIC ${GRAVELSPH_CASE_SOURCES})
target_link_libraries(gravelsph_case PUBLIC gravelsph_core gravelsph_wcsph)
if(GRAVELSPH_WITH_ISPH)
  target_link_libraries(gravelsph_case PUBLIC gravelsph_isph)
  target_compile_definitions(gravelsph_case PUBLIC GRAVELSPH_WITH_ISPH)
endif()

file(GLOB GRAVELSPH_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/analysis/*.cpp)
add_library(gravelsph_analysis STATIC ${GRAVELSPH_ANALYSIS_SOURCES})
target_link_libraries(gravelsph_analysis PUBLIC gravelsph_case)

file(GLOB GRAVELSPH_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/study/*.cpp)
add_library(gravelsph_study STATIC ${GRAVELSPH_STUDY_SOURCES})
target_link_libraries(gravelsph_study PUBLIC gravelsph_analysis)

file(GLOB GRAVELSPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(gravelsph ${GRAVELSPH_CLI_SOURCES})
target_link_libraries(gravelsph PRIVATE gravelsph_study CLI11::CLI11)

add_subdirectory(bench)
if(GRAVELSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(cmake/install.cmake)
