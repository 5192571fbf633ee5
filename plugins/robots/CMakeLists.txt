add_subdirectory(free_spheres)
add_subdirectory(ddhand)
add_subdirectory(delta_array)
