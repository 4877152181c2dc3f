# Short end-to-end runs of Algorithm 1 in the simulator, on a small world, and
# perception on rendered frames of the lab.
autochroma_test(integration_tests SOURCES learning_run_test.cpp perception_render_test.cpp
                geometric_recovery_render_test.cpp
                LIBS autochroma_sim_run autochroma_geometric_recovery)
target_compile_definitions(integration_tests
  PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

# Seed 001 end to end: free-space learning on the normal maze, and the saved
# model loaded by a camera-only robot.
autochroma_test(freespace_run_tests SOURCES freespace_run_test.cpp
                LIBS autochroma_sim_freespace)
target_compile_definitions(freespace_run_tests
  PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

# The real `autochroma run` as a process: stopped by SIGTERM and SIGINT, and
# run from a robot description.
autochroma_test(run_process_tests SOURCES run_signal_test.cpp LIBS autochroma_vision)
target_compile_definitions(run_process_tests PRIVATE AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
                           AUTOCHROMA_NOSIM_BINARY="$<TARGET_FILE:autochroma-firmware-nosim>"
                           AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(run_process_tests autochroma autochroma-firmware-nosim)
