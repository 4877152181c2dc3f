# Seed 001's free-space learning as a machine on the HSM engine.
add_library(autochroma_free_space free_space_machine.cpp)
target_include_directories(autochroma_free_space PUBLIC ${PROJECT_SOURCE_DIR}/statemachine)
target_link_libraries(autochroma_free_space PUBLIC autochroma_hsm PRIVATE autochroma_options)

# Its context on a robot with an omnidirectional camera, a laser and wheels.
add_library(autochroma_free_space_robot free_space_robot.cpp pose_error.cpp)
target_link_libraries(autochroma_free_space_robot
  PUBLIC autochroma_free_space autochroma_freespace autochroma_freespace_trainer
  PRIVATE autochroma_options)
