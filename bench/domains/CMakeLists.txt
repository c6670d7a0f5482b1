add_subdirectory(ycb)
