autochroma_test(planning_tests SOURCES planner_test.cpp world_file_test.cpp lighting_checks_test.cpp worlds_test.cpp
                navigation_test.cpp floor_geometry_test.cpp occlusion_test.cpp pinhole_test.cpp
                stations_test.cpp
                LIBS autochroma_planning autochroma_world_file)
target_compile_definitions(planning_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
