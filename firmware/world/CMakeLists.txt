# World files in protobuf text format: parsing, checks, planning configurations,
# and the conversion to what the robot is told (world_file.hpp). The target
# keeps its name from when it lived in firmware/planning.
add_library(autochroma_world_file parse.cpp check.cpp geometry.cpp world_checks.cpp sim_checks.cpp lighting_checks.cpp camera_checks.cpp
                                  wheeled_checks.cpp configs.cpp conversion.cpp)
target_include_directories(autochroma_world_file PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_world_file PUBLIC autochroma_planning autochroma_hal autochroma_proto
                      autochroma_base PRIVATE autochroma_options)
