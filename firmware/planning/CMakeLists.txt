add_library(autochroma_planning planner.cpp target_pose.cpp navigation.cpp floor_geometry.cpp
                                occlusion.cpp stations.cpp)
target_include_directories(autochroma_planning PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_planning PUBLIC autochroma_hal PRIVATE autochroma_options)

# World files in protobuf text format.
add_library(autochroma_world_file world_file.cpp)
target_link_libraries(autochroma_world_file PUBLIC autochroma_planning autochroma_proto
                      autochroma_base PRIVATE autochroma_options)
