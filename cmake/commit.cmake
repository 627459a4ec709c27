# The git commit the program is built from, which the files it writes name (src/io/program_version.cpp).
# At every build the target gravelsph_commit writes <build>/generated/gravelsph_commit.hpp, defining
# GRAVELSPH_COMMIT: the short hash, with "-dirty" when tracked files have uncommitted changes, or "" outside
# a git checkout. The header is rewritten only when that text changes, so that a new commit recompiles one
# file and a build without one recompiles nothing.
#
# Run as a script it writes the header: cmake -DSOURCE_DIR=<source> -DHEADER=<file> -P cmake/commit.cmake
if(CMAKE_SCRIPT_MODE_FILE)
  set(commit "")
  find_program(GIT_PROGRAM git)
  if(GIT_PROGRAM)
    execute_process(COMMAND ${GIT_PROGRAM} -C ${SOURCE_DIR} rev-parse --short=12 HEAD RESULT_VARIABLE failed
                    OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(failed)
      set(commit "")
    else()
      # --no-optional-locks: the build must not take the index lock from a developer's git command.
      execute_process(COMMAND ${GIT_PROGRAM} --no-optional-locks -C ${SOURCE_DIR} status --porcelain
                              --untracked-files=no
                      OUTPUT_VARIABLE changes ERROR_QUIET)
      if(changes)
        string(APPEND commit "-dirty")
      endif()
    endif()
  endif()
  set(text "// Written by cmake/commit.cmake at every build.\n#pragma once\n#define GRAVELSPH_COMMIT \"${commit}\"\n")
  set(old "")
  if(EXISTS ${HEADER})
    file(READ ${HEADER} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${HEADER} "${text}")
  endif()
  return()
endif()

set(GRAVELSPH_COMMIT_HEADER ${CMAKE_BINARY_DIR}/generated/gravelsph_commit.hpp)
add_custom_target(gravelsph_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DHEADER=${GRAVELSPH_COMMIT_HEADER}
                          -P ${CMAKE_CURRENT_LIST_FILE}
                  BYPRODUCTS ${GRAVELSPH_COMMIT_HEADER}
                  VERBATIM)
add_dependencies(gravelsph_core gravelsph_commit)
target_include_directories(gravelsph_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
