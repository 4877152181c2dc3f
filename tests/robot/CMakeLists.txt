autochroma_test(robot_file_tests SOURCES robot_file_test.cpp LIBS autochroma_robot_file)
target_compile_definitions(robot_file_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
