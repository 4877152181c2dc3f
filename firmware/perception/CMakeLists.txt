# Colour-coded objects (beacons, goals, the ball) from a frame's regions, and the
# landmark observations they give localisation.
add_library(autochroma_perception landmarks.cpp object_detector.cpp)
target_include_directories(autochroma_perception PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_perception
                      PUBLIC autochroma_vision autochroma_localization autochroma_planning
                             autochroma_hal
                      PRIVATE autochroma_options)
