autochroma_test(planning_tests SOURCES planner_test.cpp LIBS autochroma_planning)
target_include_directories(planning_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
