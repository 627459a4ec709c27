# `cmake --install build --prefix P`: the program in P/bin and, in P/share/gravelsph laid out as in the source
# tree, what it and its users need: scripts/ (the report and plot scripts, which the program finds relative
# to its own executable: src/cli/script_path.cpp), python/gravelsph/ (the package for run folders, which the
# scripts import from ../python), cases/ with their beds, and data/reference/. The two paths bin and
# share/gravelsph are fixed: the program looks for ../share/gravelsph/scripts beside its bin folder.
#
# A gravelsph.pth in P/lib/pythonX.Y/dist-packages puts the package on the path of Python X.Y (the
# /usr/bin/python3 that the scripts run with) when that folder is one of its site folders, as it is for
# P = /usr/local on Debian; for another prefix, PYTHONPATH=P/share/gravelsph/python.

set(GRAVELSPH_SHARE share/gravelsph)
install(TARGETS gravelsph RUNTIME DESTINATION bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scripts/ DESTINATION ${GRAVELSPH_SHARE}/scripts USE_SOURCE_PERMISSIONS
        FILES_MATCHING PATTERN "*.py" PATTERN __pycache__ EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/python/gravelsph DESTINATION ${GRAVELSPH_SHARE}/python
        FILES_MATCHING PATTERN "*.py" PATTERN __pycache__ EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/cases ${CMAKE_SOURCE_DIR}/data DESTINATION ${GRAVELSPH_SHARE})

execute_process(COMMAND /usr/bin/python3 -c "import sys; print(f'python{sys.version_info[0]}.{sys.version_info[1]}')"
                OUTPUT_VARIABLE GRAVELSPH_PYTHON OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(GRAVELSPH_PYTHON)
  install(CODE "
    set(pth \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/${GRAVELSPH_PYTHON}/dist-packages/gravelsph.pth\")
    message(STATUS \"Installing: \${pth}\")
    file(WRITE \"\${pth}\" \"\${CMAKE_INSTALL_PREFIX}/${GRAVELSPH_SHARE}/python\\n\")")
endif()
