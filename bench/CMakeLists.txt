find_package(benchmark REQUIRED)
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)

add_library(autochroma_bench_support STATIC bench_support.cpp)
target_link_libraries(autochroma_bench_support PUBLIC benchmark::benchmark PRIVATE autochroma_options)

add_executable(vision_bench vision_bench.cpp)
target_include_directories(vision_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vision_bench PRIVATE autochroma_bench_support autochroma_learning
                      autochroma_vision autochroma_sim OpenCV::core OpenCV::imgproc autochroma_options)

add_executable(statemachine_bench statemachine_bench.cpp)
target_include_directories(statemachine_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(statemachine_bench PRIVATE autochroma_bench_support autochroma_hsm
                      benchmark::benchmark autochroma_options)

add_executable(localization_bench localization_bench.cpp)
target_include_directories(localization_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(localization_bench PRIVATE autochroma_bench_support autochroma_localization
                      benchmark::benchmark autochroma_options)

add_executable(sim_bench sim_bench.cpp)
target_include_directories(sim_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sim_bench PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_link_libraries(sim_bench PRIVATE autochroma_bench_support autochroma_sim
                      autochroma_world_file benchmark::benchmark autochroma_options)

add_executable(link_bench link_bench.cpp)
target_include_directories(link_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(link_bench PRIVATE autochroma_bench_support autochroma_link
                      autochroma_base benchmark::benchmark autochroma_options)

# Seed 001's free-space classifiers: our EM beside cv::ml::EM, and the
# lookup-table classification of a bird-eye image.
find_package(OpenCVModules REQUIRED COMPONENTS core ml)
add_executable(freespace_bench freespace_bench.cpp em_benchmarks.cpp em_comparison.cpp)
target_include_directories(freespace_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(freespace_bench PRIVATE autochroma_bench_support
                      autochroma_freespace_classifier autochroma_freespace OpenCV::core OpenCV::ml
                      benchmark::benchmark autochroma_options)

# One frame of the firmware's work without rendering, at 208x160 and 640x480
# (issue 24's embedded budget).
add_executable(frame_work_bench frame_work_bench.cpp)
target_include_directories(frame_work_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(frame_work_bench PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_link_libraries(frame_work_bench PRIVATE autochroma_bench_support autochroma_sim_run
                      benchmark::benchmark autochroma_options)

# SIGTERM to exit of a running `autochroma run` (the stop target: 200 ms).
add_executable(signal_stop_bench signal_stop_bench.cpp)
target_include_directories(signal_stop_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(signal_stop_bench PRIVATE AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
                           AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_link_libraries(signal_stop_bench PRIVATE benchmark::benchmark autochroma_options)
add_dependencies(signal_stop_bench autochroma)

# A sync read of four emulated Dynamixel servos, round trip over a pty, with
# and without 1 Mbps wire time (issue 25's target: at most 2 ms).
add_executable(dynamixel_bench dynamixel_bench.cpp)
target_link_libraries(dynamixel_bench PRIVATE autochroma_dynamixel_emulator autochroma_dynamixel
                      autochroma_hal_emulators benchmark::benchmark autochroma_options)

# The map-health monitor per frame: its evidence (expectedPixels) and observe(),
# beside frame_work_bench's figure for the rest of a frame (issue 27).
add_executable(map_health_bench map_health_bench.cpp)
target_compile_definitions(map_health_bench PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_link_libraries(map_health_bench PRIVATE autochroma_sim_run autochroma_candidate_tracking
                      autochroma_learning benchmark::benchmark autochroma_options)

# Colour constancy per bird-eye view (issue 28): gray-world and white-patch
# gains, applying them, and both, beside a plain copy of the view.
add_executable(colour_constancy_bench colour_constancy_bench.cpp)
target_include_directories(colour_constancy_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(colour_constancy_bench PRIVATE
                           AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_link_libraries(colour_constancy_bench PRIVATE autochroma_bench_support
                      autochroma_freespace_trainer autochroma_sim autochroma_world_file
                      benchmark::benchmark autochroma_options)

# The scan matcher per laser scan: one match, one likelihood-field build, and
# LocalScanMap::correct along a drive (issue 28, item 2).
add_executable(scan_match_bench scan_match_bench.cpp)
target_include_directories(scan_match_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(scan_match_bench PRIVATE autochroma_bench_support autochroma_freespace
                      benchmark::benchmark autochroma_options)

# Forwarding latency on loopback: a frame through the ground station's
# forwarding path against the same socket pair direct (issue 29: <= 1 ms added).
add_executable(forward_bench forward_bench.cpp)
target_include_directories(forward_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(forward_bench PRIVATE autochroma_bench_support autochroma_gs_core
                      benchmark::benchmark autochroma_options)
