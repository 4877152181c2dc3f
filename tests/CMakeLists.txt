find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module; every TEST becomes its own ctest entry.
function(autochroma_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest GTest::gtest_main
                        autochroma_options)
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 120)
endfunction()

autochroma_test(base_tests
  SOURCES base/crc32_test.cpp base/atomic_file_test.cpp base/random_test.cpp
  LIBS autochroma_base)

autochroma_test(vision_tests
  SOURCES
    vision/color_space_test.cpp
    vision/gaussian_model_test.cpp
    vision/histogram_model_test.cpp
    vision/color_map_test.cpp
    vision/color_map_file_test.cpp
    vision/segmentation_test.cpp
    vision/regions_test.cpp
    vision/visualize_test.cpp
    vision/image_io_test.cpp
  LIBS autochroma_vision autochroma_image_io)

# Replaces global operator new to count allocations, so it is a binary of its own.
autochroma_test(regions_allocation_tests
  SOURCES vision/regions_allocation_test.cpp support/counting_new.cpp
  LIBS autochroma_vision)

autochroma_test(learning_tests
  SOURCES learning/goodness_of_fit_test.cpp learning/color_learner_test.cpp
          learning/color_ledger_test.cpp
  LIBS autochroma_learning)

autochroma_test(app_tests
  SOURCES app/cli_args_test.cpp app/json_writer_test.cpp
  LIBS autochroma_app_support)

# The experiment tables' arithmetic, on made-up runs.
autochroma_test(experiment_tables_tests
  SOURCES app/experiment_tables_test.cpp
  LIBS autochroma_run)

# Runs the real `autochroma` executable; autochroma_vision writes the small
# colour maps the error cases start from.
autochroma_test(autochroma_cli_tests
  SOURCES app/autochroma_cli_test.cpp
  LIBS autochroma_vision)
target_compile_definitions(autochroma_cli_tests
  PRIVATE AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>")
add_dependencies(autochroma_cli_tests autochroma)

add_subdirectory(statemachine)
add_subdirectory(planning)
add_subdirectory(hal)
add_subdirectory(localization)
add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(integration)
add_subdirectory(link)
add_subdirectory(hal_linux)
add_subdirectory(telemetry)
add_subdirectory(groundstation)
add_subdirectory(freespace)
add_subdirectory(freespace_classifier)
