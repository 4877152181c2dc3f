find_package(GTest REQUIRED)
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs)
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/precompiled_headers.cmake)

# The ARM subset (docs/cross.md), declared here and nowhere else: the test
# binaries that run under qemu in CI (`make test-cross`). Their tests carry
# the label `arm` besides their own, and the target autochroma_arm_tests
# builds them and nothing more. Kept to what runs in seconds under qemu,
# which runs Eigen's arithmetic about 40x slower than the host.
set(AUTOCHROMA_ARM_TESTS
  base_tests hsm_tests hsm_allocation_tests color_learning_tests free_space_machine_tests
  link_tests vision_tests learning_tests state_tests portability_tests)
add_custom_target(autochroma_arm_tests)

# Under qemu a process start costs ~0.6 s (the dynamic linking of OpenCV's
# 139 libraries, emulated), and a test binary of 150 tests that runs in 10 s
# as one process takes 100 s as 150. The cross presets therefore make each
# test binary one ctest entry; its output still names every failing TEST.
option(AUTOCHROMA_TEST_PER_BINARY "One ctest entry per test binary, not per TEST" OFF)

# Labels the tests of binary `name` with `labels`, and `arm` too when it is
# in the ARM subset (which then builds it). Per TEST, gtest_discover_tests
# gives `labels` (its PROPERTIES cannot carry a list); the tests are only
# known when ctest reads the directory, so `arm` is added there, by a file
# ctest includes after the discovered tests, over their list (<name>_TESTS).
function(autochroma_test_labels name labels)
  if(name IN_LIST AUTOCHROMA_ARM_TESTS)
    list(APPEND labels arm)
    add_dependencies(autochroma_arm_tests ${name})
  endif()
  if(AUTOCHROMA_TEST_PER_BINARY)
    set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  elseif(arm IN_LIST labels)
    set(file ${CMAKE_CURRENT_BINARY_DIR}/${name}_arm_labels.cmake)
    file(WRITE ${file}
      "foreach(test IN LISTS ${name}_TESTS)\n"
      "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${labels}\")\n"
      "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
  endif()
endfunction()

# One test binary per module; every TEST becomes its own ctest entry (unless
# AUTOCHROMA_TEST_PER_BINARY).
function(autochroma_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest GTest::gtest_main
                        autochroma_options)
  autochroma_use_test_pch(${name})
  if(AUTOCHROMA_TEST_PER_BINARY)
    add_test(NAME ${name} COMMAND ${name})
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 120)
  endif()
  autochroma_test_labels(${name} unit)
endfunction()

# A short sim run of the firmware binary itself, in the ARM subset: the loop
# (two colours learnt and validated in 10 s of robot time), the map and the
# run's output, on the target (under qemu when cross). The localisation walk
# is left out: it is 18 s of the host's 20, and far longer under qemu.
#
# Cross builds given the host's firmware (AUTOCHROMA_HOST_FIRMWARE, which
# `make test-cross` sets to build/release's) also run it on the host, and
# check that the target learnt bit for bit what the host learnt (the same
# models and map), and that each one's sensor log (hal/log) replays on the
# other (`autochroma replay` compares every output bit for bit).
set(AUTOCHROMA_HOST_FIRMWARE "" CACHE FILEPATH
    "Cross builds: the host's autochroma, whose short sim run the target's must equal")
set(short_sim_run ${CMAKE_CURRENT_BINARY_DIR}/short-sim-run)
set(compare_with_host OFF)
set(target_record "")
if(CMAKE_CROSSCOMPILING AND AUTOCHROMA_HOST_FIRMWARE)
  set(compare_with_host ON)
  set(target_record --record ${short_sim_run}/target.log)
endif()
set(short_sim_run_args run --world ${PROJECT_SOURCE_DIR}/worlds/lab.textproto --max-time 10
    --seed 1 --skip-localization)

# Each run starts from no output, so nothing below sees an old one.
add_test(NAME short_sim_run_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${short_sim_run})
set_tests_properties(short_sim_run_clean PROPERTIES LABELS "integration;arm"
                     FIXTURES_SETUP short_sim_run_clean)
add_test(NAME firmware_short_sim_run
  COMMAND autochroma ${short_sim_run_args} --out ${short_sim_run}/target ${target_record})
set_tests_properties(firmware_short_sim_run PROPERTIES LABELS "integration;arm" TIMEOUT 600
                     FIXTURES_REQUIRED short_sim_run_clean FIXTURES_SETUP short_sim_run)
add_dependencies(autochroma_arm_tests autochroma)

if(compare_with_host)
  add_test(NAME host_short_sim_run
    COMMAND ${AUTOCHROMA_HOST_FIRMWARE} ${short_sim_run_args} --out ${short_sim_run}/host
            --record ${short_sim_run}/host.log)
  set_tests_properties(host_short_sim_run PROPERTIES LABELS "integration;arm"
                       FIXTURES_REQUIRED short_sim_run_clean FIXTURES_SETUP short_sim_run)
  foreach(file colormap.bin models.textproto)
    add_test(NAME short_sim_run_${file}_equals_the_hosts
      COMMAND ${CMAKE_COMMAND} -E compare_files ${short_sim_run}/target/${file}
              ${short_sim_run}/host/${file})
  endforeach()
  add_test(NAME target_replays_the_hosts_sensor_log
    COMMAND autochroma replay ${short_sim_run}/host.log --out ${short_sim_run}/target-replay)
  add_test(NAME host_replays_the_targets_sensor_log
    COMMAND ${AUTOCHROMA_HOST_FIRMWARE} replay ${short_sim_run}/target.log
            --out ${short_sim_run}/host-replay)
  set_tests_properties(short_sim_run_colormap.bin_equals_the_hosts
    short_sim_run_models.textproto_equals_the_hosts target_replays_the_hosts_sensor_log
    host_replays_the_targets_sensor_log
    PROPERTIES LABELS "integration;arm" FIXTURES_REQUIRED short_sim_run)
endif()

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
    vision/picture_labels_test.cpp
    vision/color_map_picture_test.cpp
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
          learning/color_ledger_test.cpp learning/binned_divergence_test.cpp
          learning/model_draws_test.cpp
          learning/map_health_test.cpp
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
          app/illumination_tables_test.cpp app/experiment_shard_test.cpp
  LIBS autochroma_experiment_tables)
autochroma_test(freespace_constancy_tables_tests
  SOURCES app/freespace_constancy_tables_test.cpp app/experiment_freespace_shard_test.cpp
          app/experiment_drive_shard_test.cpp
  LIBS autochroma_sim_freespace autochroma_sim_freespace_drive)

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

# `experiment freespace-drive` in three shards merged against one run: about
# 20 s of CPU (the learning), so integration only: the sanitizer build
# (AUTOCHROMA_BUILD_INTEGRATION_TESTS OFF) neither builds nor runs it.
if(AUTOCHROMA_BUILD_INTEGRATION_TESTS)
  add_executable(experiment_drive_cli_tests app/experiment_drive_cli_test.cpp)
  autochroma_use_test_pch(experiment_drive_cli_tests)
  target_link_libraries(experiment_drive_cli_tests PRIVATE GTest::gmock GTest::gtest
                        GTest::gtest_main autochroma_options)
  target_compile_definitions(experiment_drive_cli_tests PRIVATE
    AUTOCHROMA_LAB_BINARY="$<TARGET_FILE:autochroma-lab>"
    AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(experiment_drive_cli_tests autochroma-lab)
  gtest_discover_tests(experiment_drive_cli_tests PROPERTIES LABELS integration TIMEOUT 300
                       DISCOVERY_TIMEOUT 120)
endif()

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
if(AUTOCHROMA_BUILD_INTEGRATION_TESTS)
  add_subdirectory(packaging)
endif()
add_subdirectory(hal_linux)
add_subdirectory(emulators)
add_subdirectory(calibration)
add_subdirectory(telemetry)
add_subdirectory(groundstation)
add_subdirectory(freespace)
add_subdirectory(freespace_classifier)
add_subdirectory(freespace_drive)
add_subdirectory(record)
add_subdirectory(flash)
add_subdirectory(portability)
# node-mavlink against our MAVLink (issue 29): integration only, host only.
if(AUTOCHROMA_BUILD_INTEGRATION_TESTS AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(interop)
endif()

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
