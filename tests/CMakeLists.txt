find_package(GTest REQUIRED)
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs)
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
    vision/lens_rectifier_test.cpp
    vision/png_encoder_test.cpp
  LIBS autochroma_vision autochroma_image_io OpenCV::imgcodecs OpenCV::core)

# Replaces global operator new to count allocations, so it is a binary of its own.
autochroma_test(regions_allocation_tests
  SOURCES vision/regions_allocation_test.cpp support/counting_new.cpp
  LIBS autochroma_vision)

autochroma_test(learning_tests
  SOURCES learning/goodness_of_fit_test.cpp learning/color_learner_test.cpp
          learning/color_ledger_test.cpp
  LIBS autochroma_learning)

# Hand-labelled frames: the --classes spec, masks from disk, scoring against
# labels, and the labelled map, its baselines and leave-one-out (synthetic).
autochroma_test(labelled_tests
  SOURCES vision/label_classes_test.cpp vision/label_scoring_test.cpp vision/color_map_priors_test.cpp
          vision/labelled_frames_test.cpp learning/labelled_learning_test.cpp
  LIBS autochroma_learning autochroma_image_io)

# The labelled map on the real MSL frames of testdata/realdata (a copy in the
# repository, so a clean clone has it), leave-one-image-out.
autochroma_test(realdata_tests
  SOURCES realdata/realdata_test.cpp
  LIBS autochroma_learning autochroma_image_io)
target_compile_definitions(realdata_tests PRIVATE
  AUTOCHROMA_REALDATA_DIR="${PROJECT_SOURCE_DIR}/testdata/realdata/dev")

# `learn` and `segment --labels` through the real executable.
autochroma_test(labelled_cli_tests
  SOURCES app/labelled_cli_test.cpp
  LIBS autochroma_image_io)
target_compile_definitions(labelled_cli_tests PRIVATE AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>")
add_dependencies(labelled_cli_tests autochroma)

# `devices` through the real executable, against emulators on ptys here.
autochroma_test(devices_cli_tests
  SOURCES app/devices_cli_test.cpp
  LIBS autochroma_dynamixel_emulator autochroma_scip2_emulator autochroma_hal_emulators)
target_compile_definitions(devices_cli_tests PRIVATE AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
                           AUTOCHROMA_LAB_BINARY="$<TARGET_FILE:autochroma-lab>")
add_dependencies(devices_cli_tests autochroma autochroma-lab)

# `calibrate` through the real executable, on rendered chessboard views.
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs)
autochroma_test(calibrate_cli_tests
  SOURCES app/calibrate_cli_test.cpp
  LIBS autochroma_robot_file autochroma_hal OpenCV::core OpenCV::imgcodecs)
target_compile_definitions(calibrate_cli_tests PRIVATE
  AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>" AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(calibrate_cli_tests autochroma)

autochroma_test(app_tests
  SOURCES app/cli_args_test.cpp app/json_writer_test.cpp
  LIBS autochroma_app_support)

# The experiment tables' arithmetic, on made-up runs.
autochroma_test(experiment_tables_tests
  SOURCES app/experiment_tables_test.cpp app/ablation_generalisation_tables_test.cpp
  LIBS autochroma_experiment_tables)

# Runs the real `autochroma` and `autochroma-lab` executables (and the
# firmware built without the simulator); autochroma_vision writes the small
# colour maps the error cases start from.
autochroma_test(autochroma_cli_tests
  SOURCES app/autochroma_cli_test.cpp app/data_path_test.cpp
  LIBS autochroma_vision autochroma_app_support)
target_compile_definitions(autochroma_cli_tests PRIVATE
  AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
  AUTOCHROMA_LAB_BINARY="$<TARGET_FILE:autochroma-lab>"
  AUTOCHROMA_NOSIM_BINARY="$<TARGET_FILE:autochroma-firmware-nosim>"
  AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(autochroma_cli_tests autochroma autochroma-lab autochroma-firmware-nosim)

# `experiment camera-ablation` and `generalisation` through autochroma-lab,
# on one world, one trial and short runs.
autochroma_test(experiment_cli_tests
  SOURCES app/experiment_cli_test.cpp
  LIBS)
target_compile_definitions(experiment_cli_tests PRIVATE
  AUTOCHROMA_LAB_BINARY="$<TARGET_FILE:autochroma-lab>"
  AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(experiment_cli_tests autochroma-lab)

# The firmware built without the simulator links no simulator code: no symbol
# of namespace autochroma::sim, and none of the renderer's or the evaluation's.
add_test(NAME firmware_without_sim_links_no_sim_code
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:autochroma-firmware-nosim>
          -DWITH_SIM=$<TARGET_FILE:autochroma>
          -P ${PROJECT_SOURCE_DIR}/tests/layering/check_no_sim_symbols.cmake)
set_tests_properties(firmware_without_sim_links_no_sim_code PROPERTIES LABELS "unit;layering")

# The firmware maps OpenCV's codecs and video I/O only through the plugin.
foreach(binary autochroma autochroma-firmware-nosim)
  add_test(NAME ${binary}_links_no_opencv_codecs
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${binary}>
            -P ${PROJECT_SOURCE_DIR}/tests/layering/check_no_codec_libs.cmake)
  set_tests_properties(${binary}_links_no_opencv_codecs PROPERTIES LABELS "unit;layering")
endforeach()

add_subdirectory(statemachine)
add_subdirectory(planning)
add_subdirectory(robot)
add_subdirectory(hal)
add_subdirectory(localization)
add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(integration)
add_subdirectory(state)
add_subdirectory(link)
add_subdirectory(packaging)
add_subdirectory(hal_linux)
add_subdirectory(emulators)
add_subdirectory(calibration)
add_subdirectory(telemetry)
add_subdirectory(groundstation)
add_subdirectory(freespace)
add_subdirectory(freespace_classifier)
add_subdirectory(record)
add_subdirectory(flash)

# Dependencies point one way (app -> statemachine -> firmware -> hal/proto ->
# base) and includes match links: read off a fresh configure's
# `cmake --graphviz` (tests/layering/check_layers.cmake). The second test
# injects an upward edge and must fail, so the check is known to bite.
add_test(NAME layering_dependencies_point_down
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layering/graph
          -P ${PROJECT_SOURCE_DIR}/tests/layering/check_layers.cmake)
add_test(NAME layering_check_rejects_an_upward_edge
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layering/injected
          -DINJECT=autochroma_base->autochroma_vision
          -P ${PROJECT_SOURCE_DIR}/tests/layering/check_layers.cmake)
set_tests_properties(layering_check_rejects_an_upward_edge PROPERTIES WILL_FAIL TRUE)
set_tests_properties(layering_dependencies_point_down layering_check_rejects_an_upward_edge
  PROPERTIES LABELS "layering")

# The learning loop on a HAL double: no simulator linked.
autochroma_test(run_loop_tests
  SOURCES app/learning_run_hal_test.cpp app/cycle_timing_test.cpp
  LIBS autochroma_run)

# The firmware's side of the systemd service: sd_notify against a socket
# the test binds (issue 26, docs/packaging.md).
autochroma_test(service_notify_tests
  SOURCES app/service_notify_test.cpp
  LIBS autochroma_service_notify)

# A run that starts from restored colours, and the state keeper around it,
# on a HAL double (docs/state.md).
autochroma_test(state_keeper_tests
  SOURCES app/state_keeper_test.cpp
  LIBS autochroma_state_keeper)

# An installed firmware finds its worlds from anywhere (share/autochroma/).
add_test(NAME installed_firmware_finds_its_worlds
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check
          -P ${PROJECT_SOURCE_DIR}/tests/app/check_install.cmake)
set_tests_properties(installed_firmware_finds_its_worlds PROPERTIES LABELS "integration")

# Dynamixel Protocol 2.0 (docs/dynamixel.md): the codec against the e-Manual's
# packets, the parsers on malformed input, the bus emulator's dynamics and
# faults, and the bus and joints over real ptys. None opens /dev/tty*.
autochroma_test(dynamixel_tests
  SOURCES dynamixel/protocol_test.cpp dynamixel/packet_parser_test.cpp
          dynamixel/dynamixel_bus_emulator_test.cpp dynamixel/bus_test.cpp dynamixel/dynamixel_joints_test.cpp
          dynamixel/diff_drive_test.cpp
  LIBS autochroma_dynamixel autochroma_dynamixel_emulator autochroma_hal_emulators)

# The Hokuyo SCIP 2.0 laser driver and its emulator (docs/scip2.md).
add_subdirectory(scip2)
