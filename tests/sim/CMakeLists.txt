autochroma_test(sim_tests SOURCES ray_test.cpp renderer_test.cpp sim_robot_test.cpp light_cache_test.cpp
                LIBS autochroma_sim autochroma_world_file)
target_compile_definitions(sim_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
