# What the robot is told about its world (world_model.hpp): data alone, so the
# modules below planning (localization) use it without linking planning.
add_library(autochroma_world_model INTERFACE)
target_include_directories(autochroma_world_model INTERFACE ${PROJECT_SOURCE_DIR}/firmware)

add_library(autochroma_planning planner.cpp target_pose.cpp pinhole.cpp navigation.cpp
                                floor_geometry.cpp occlusion.cpp stations.cpp)
target_include_directories(autochroma_planning PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_planning PUBLIC autochroma_world_model autochroma_hal
                      autochroma_base PRIVATE autochroma_options)
