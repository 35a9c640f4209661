add_subdirectory(common)
add_subdirectory(experiment)
add_subdirectory(headless)
add_subdirectory(dronesim)
