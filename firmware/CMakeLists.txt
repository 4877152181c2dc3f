add_subdirectory(util)
add_subdirectory(vision)
add_subdirectory(learning)
add_subdirectory(planning)
