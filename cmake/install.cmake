# What `cmake --install` installs, and the commit that the program names in what it writes.
include(${CMAKE_CURRENT_LIST_DIR}/commit.cmake)
