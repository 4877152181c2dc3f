# Algorithm 1 of seed 000 as a machine on the HSM engine.
add_library(autochroma_color_learning color_learning_machine.cpp)
target_include_directories(autochroma_color_learning PUBLIC ${PROJECT_SOURCE_DIR}/statemachine)
target_link_libraries(autochroma_color_learning PUBLIC autochroma_hsm PRIVATE autochroma_options)

# Its context on the robot: a thin adapter from the machine to the firmware
# modules (localiser, candidate tracker, learner and ledger, planner).
# robot_context_operating.cpp: the work after learning (issue 27).
add_library(autochroma_color_learning_robot robot_context.cpp robot_context_operating.cpp
                                            runner.cpp)
target_link_libraries(autochroma_color_learning_robot
  PUBLIC autochroma_color_learning autochroma_planning autochroma_learning autochroma_vision
         autochroma_perception autochroma_candidate_tracking autochroma_geometric_recovery
         autochroma_localization
  PRIVATE autochroma_options)
