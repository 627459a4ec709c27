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

# A missing dependency stops configure with the Debian package to install.
macro(gravelsph_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "gravelsph: missing dependency; install it with\n  apt-get install -y ${package}\n(or run scripts/install-deps.sh)")
  endif()
endmacro()

find_package(OpenMP COMPONENTS CXX)
gravelsph_require(OpenMP_CXX_FOUND "g++ (libgomp)")
find_package(Eigen3 3.3 QUIET NO_MODULE)
gravelsph_require(Eigen3_FOUND libeigen3-dev)
find_package(fmt QUIET)
gravelsph_require(fmt_FOUND libfmt-dev)
find_package(CLI11 QUIET)
gravelsph_require(CLI11_FOUND libcli11-dev)
find_package(tomlplusplus QUIET)
gravelsph_require(tomlplusplus_FOUND libtomlplusplus-dev)
# One HDF5 for the project and PETSc: the Open MPI build (PETSc links it; two HDF5s in one process clash).
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 QUIET COMPONENTS C)
gravelsph_require(HDF5_FOUND libhdf5-dev)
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

add_compile_options(-Wall -Wextra -Wpedantic)
if(GRAVELSPH_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
# -fno-math-errno: sqrt needs no errno check and no library call in the pair loop.
add_compile_options($<$<CONFIG:Release>:-O3> -fno-math-errno)

# Shared layer: particles, kernels, neighbours, closures, boundaries, I/O.
file(GLOB_RECURSE GRAVELSPH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER GRAVELSPH_CORE_SOURCES EXCLUDE REGEX ".*/src/cli/.*")
file(GLOB_RECURSE GRAVELSPH_SCHEME_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wcsph/*.cpp
     ${CMAKE_SOURCE_DIR}/isph/*.cpp ${CMAKE_SOURCE_DIR}/mesh/*.cpp)
add_library(gravelsph_lib STATIC ${GRAVELSPH_CORE_SOURCES} ${GRAVELSPH_SCHEME_SOURCES})
target_include_directories(gravelsph_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_include_directories(gravelsph_lib SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR} ${UMFPACK_INCLUDE_DIR})
target_link_libraries(gravelsph_lib PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen fmt::fmt
                      tomlplusplus::tomlplusplus hdf5::hdf5 MPI::MPI_C PkgConfig::PETSC ${CHOLMOD_LIBRARY}
                      ${UMFPACK_LIBRARY})
target_compile_definitions(gravelsph_lib PUBLIC GRAVELSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GRAVELSPH_VERSION="${PROJECT_VERSION}")

file(GLOB GRAVELSPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(gravelsph ${GRAVELSPH_CLI_SOURCES})
target_link_libraries(gravelsph PRIVATE gravelsph_lib CLI11::CLI11)

# The commit of `gravelsph --version`: `git describe` when the build is configured, and again whenever
# the checkout's HEAD moves; "unknown" outside a git checkout. Only src/cli/version.cpp sees it, so that
# a new commit recompiles that file alone.
set(GRAVELSPH_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE git_describe RESULT_VARIABLE git_status OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_status EQUAL 0 AND git_describe)
    set(GRAVELSPH_GIT_COMMIT "${git_describe}")
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path HEAD --symbolic-full-name HEAD
                    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE git_head OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    string(REPLACE "\n" ";" git_head "${git_head}")
    list(GET git_head 0 git_head_file)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_head_file})
    list(LENGTH git_head git_head_parts)
    if(git_head_parts GREATER 1)
      list(GET git_head 1 git_branch)
      execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path ${git_branch} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                      OUTPUT_VARIABLE git_branch_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      if(EXISTS "${git_branch_file}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_branch_file})
      endif()
    endif()
  endif()
endif()
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/cli/version.cpp PROPERTIES
                            COMPILE_DEFINITIONS "GRAVELSPH_GIT_COMMIT=\"${GRAVELSPH_GIT_COMMIT}\"")

add_subdirectory(bench)
if(GRAVELSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
