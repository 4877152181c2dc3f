autochroma_test(sim_tests SOURCES ray_test.cpp renderer_test.cpp sim_robot_test.cpp light_cache_test.cpp
                texture_test.cpp wheeled_robot_test.cpp laser_scanner_test.cpp
                omni_renderer_test.cpp maze_worlds_test.cpp face_view_test.cpp
                surface_shading_test.cpp camera_defects_test.cpp camera_world_test.cpp lighting_schedule_test.cpp relighting_test.cpp
                omni_illuminant_test.cpp
                LIBS autochroma_sim autochroma_world_file autochroma_vision)
target_compile_definitions(sim_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Pictures of a maze world and a rough free-space difficulty check, for people
# (not part of the test suite): sim_omni_preview WORLD OUT_DIR [frames].
add_executable(sim_omni_preview omni_preview.cpp)
target_link_libraries(sim_omni_preview PRIVATE autochroma_sim autochroma_world_file
                      autochroma_image_io autochroma_options)
