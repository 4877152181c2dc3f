# The simulator backend: the world's scene, the ray-cast renderer, and (for the
# vision benchmarks) a synthetic field view.
add_library(autochroma_sim synthetic_field.cpp scene.cpp lighting.cpp light_cache.cpp renderer.cpp sim_robot.cpp)
target_include_directories(autochroma_sim PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(autochroma_sim PUBLIC autochroma_hal autochroma_util autochroma_proto
                      PRIVATE autochroma_options)
