add_library(autochroma_planning planner.cpp target_pose.cpp navigation.cpp floor_geometry.cpp
                                occlusion.cpp stations.cpp)
target_include_directories(autochroma_planning PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_planning PUBLIC autochroma_hal PRIVATE autochroma_options)
