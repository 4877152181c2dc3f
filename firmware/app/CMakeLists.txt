add_library(autochroma_app_support STATIC cli_args.cpp)
target_include_directories(autochroma_app_support PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_app_support PUBLIC autochroma_util PRIVATE autochroma_options)

add_executable(autochroma main.cpp vision_demo.cpp segment_command.cpp)
target_link_libraries(autochroma PRIVATE autochroma_app_support autochroma_learning
                      autochroma_image_io autochroma_sim autochroma_options)
