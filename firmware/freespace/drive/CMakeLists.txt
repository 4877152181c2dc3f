# Issue 28, item 5: driving a route on what the robot senses. The fused
# free-space map (or the laser's grid) as an obstacle raster, a navigation
# function over it, a dynamic-window local planner, the route in the robot's
# own frame, and the blind baseline that only has bumps.
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)
add_library(autochroma_freespace_drive obstacle_raster.cpp navigation_field.cpp local_planner.cpp
                                       route_follower.cpp bump_driver.cpp free_space_driver.cpp)
target_include_directories(autochroma_freespace_drive PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_freespace_drive
  PUBLIC autochroma_freespace autochroma_freespace_trainer autochroma_hal autochroma_base
         OpenCV::core
  PRIVATE OpenCV::imgproc autochroma_options)
