add_subdirectory(drawing)
add_subdirectory(ycb)
