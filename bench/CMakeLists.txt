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
add_executable(freespace_bench freespace_bench.cpp)
target_include_directories(freespace_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(freespace_bench PRIVATE autochroma_bench_support
                      autochroma_freespace_classifier autochroma_freespace OpenCV::core OpenCV::ml
                      benchmark::benchmark autochroma_options)
