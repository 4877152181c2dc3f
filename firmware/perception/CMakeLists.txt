# Colour-coded objects (beacons, goals, the ball) from a frame's regions, the
# landmark observations they give localisation, and the localiser that runs
# both with the particle filter.
add_library(autochroma_perception landmarks.cpp object_detector.cpp beacon_detection.cpp
                                  goal_detection.cpp ball_detection.cpp landmark_localiser.cpp
                                  relocalisation.cpp)
target_include_directories(autochroma_perception PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_perception
                      PUBLIC autochroma_vision autochroma_localization autochroma_planning
                             autochroma_hal autochroma_base
                      PRIVATE autochroma_options)

# The candidate region of the colour being learnt, frame by frame: where it
# should be, where it is (visual feedback), its samples and Valid().
add_library(autochroma_candidate_tracking candidate_tracker.cpp candidate_search.cpp
                                          candidate_pixels.cpp neighbour_anchor.cpp occluders.cpp
                                          valid_check.cpp refinement_targets.cpp
                                          expected_pixels.cpp)
target_include_directories(autochroma_candidate_tracking PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_candidate_tracking
                      PUBLIC autochroma_vision autochroma_planning autochroma_hal
                      PRIVATE autochroma_options)

# The pose from the world model's geometry when no landmark is known: the
# silhouettes of the learnt and unlearnt colours matched over the filter's
# uncertainty (seed 000's future work on recovery).
add_library(autochroma_geometric_recovery silhouette.cpp geometric_recovery.cpp
                                          recovery_procedure.cpp)
target_include_directories(autochroma_geometric_recovery PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_geometric_recovery
                      PUBLIC autochroma_vision autochroma_localization autochroma_planning
                             autochroma_hal
                      PRIVATE autochroma_options)
