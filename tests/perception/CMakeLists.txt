# autochroma_test() by hand, to give every test a "perception." prefix so that
# `ctest -R perception` selects them. counting_new.cpp replaces the global
# allocation functions, to check that detect() allocates nothing after its
# first frame; it only counts, so the other tests are unaffected. The
# candidate tracker's parts (search, anchor, Valid(), refinement targets) and
# the relocaliser are tested here too.
add_executable(perception_tests
  landmarks_test.cpp object_detector_test.cpp localization_test.cpp landmark_localiser_test.cpp
  candidate_search_test.cpp neighbour_anchor_test.cpp valid_check_test.cpp
  refinement_targets_test.cpp relocalisation_test.cpp candidate_tracker_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp)
autochroma_use_test_pch(perception_tests)
target_include_directories(perception_tests
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(perception_tests PRIVATE autochroma_perception autochroma_candidate_tracking
                      autochroma_world_file
                      GTest::gmock GTest::gtest GTest::gtest_main autochroma_options)
target_compile_definitions(perception_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(perception_tests TEST_PREFIX "perception."
                     PROPERTIES LABELS unit DISCOVERY_TIMEOUT 120)

# The map-health monitor's evidence on the simulator's renders of the lab and
# corridor 1, against the renderer's ground truth; and the monitor on it with
# the lab's ground-truth map (app/sim/evaluation.hpp, hence autochroma_sim_run).
add_executable(expected_pixels_tests expected_pixels_test.cpp map_health_render_test.cpp)
autochroma_use_test_pch(expected_pixels_tests)
target_include_directories(expected_pixels_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(expected_pixels_tests PRIVATE autochroma_candidate_tracking autochroma_sim
                      autochroma_world_file autochroma_vision autochroma_learning
                      autochroma_sim_run GTest::gtest GTest::gtest_main autochroma_options)
target_compile_definitions(expected_pixels_tests
                           PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(expected_pixels_tests TEST_PREFIX "perception."
                     PROPERTIES LABELS unit DISCOVERY_TIMEOUT 120)
