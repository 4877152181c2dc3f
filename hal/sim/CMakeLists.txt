# The simulator backend: the world's scene, the ray-cast renderer, and (for the
# vision benchmarks) a synthetic field view; seed 001's wheeled robot with its
# omnidirectional camera and laser.
add_library(autochroma_sim synthetic_field.cpp scene.cpp lighting.cpp lighting_schedule.cpp light_cache.cpp texture.cpp
            surface_shading.cpp camera_model.cpp camera_effects.cpp sensor_stage.cpp renderer.cpp sim_robot.cpp legged_robot_hal.cpp wheeled_robot.cpp
            wheeled_robot_hal.cpp laser_caster.cpp laser_scanner.cpp omni_renderer.cpp)
target_include_directories(autochroma_sim PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(autochroma_sim PUBLIC autochroma_hal autochroma_base autochroma_proto
                      PRIVATE autochroma_options)
