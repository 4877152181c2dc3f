# The two binaries and what they share.
#   autochroma      the firmware a robot is flashed with: run, segment, and the
#                   commands of the HAL backends it is linked with
#   autochroma-lab  the research tools on the simulator: experiment, render,
#                   vision-demo, the evaluation walk and the plots
# AUTOCHROMA_WITH_SIM=OFF builds `autochroma` with no simulator (for packages);
# autochroma-firmware-nosim is that build of it, made in every test build so
# that a test can prove it links no simulator code.
include(GNUInstallDirs)
option(AUTOCHROMA_WITH_SIM "Link the simulator into autochroma as its default backend" ON)

# --- Firmware: no simulator type below this line until the sim-side section.
add_library(autochroma_app_support STATIC cli_args.cpp data_path.cpp dispatch.cpp)
target_include_directories(autochroma_app_support PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_compile_definitions(autochroma_app_support
  PRIVATE AUTOCHROMA_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/autochroma")
target_link_libraries(autochroma_app_support PUBLIC autochroma_base PRIVATE autochroma_options)

# A learning run on any RobotHal, and what it leaves on disk.
add_library(autochroma_run STATIC learning_run.cpp run_output.cpp cycle_timing.cpp stop_signal.cpp
  run_hooks.cpp)
target_link_libraries(autochroma_run
  PUBLIC autochroma_app_support autochroma_color_learning_robot autochroma_world_file
         autochroma_proto autochroma_image_io
  PRIVATE autochroma_vision_wire autochroma_options)

# The robot's parameters: the wire's specs bound by name to the fields of
# both runs (colour learning and free space), which is why it is app-level.
add_library(autochroma_robot_params STATIC robot_params.cpp)
target_link_libraries(autochroma_robot_params
  PUBLIC autochroma_telemetry autochroma_wire autochroma_color_learning_robot
         autochroma_freespace_trainer
  PRIVATE autochroma_options)

# `run --telemetry URL`: the run streamed over a byte link (issue 5).
# Issue 27: the map-health monitor's figures and alerts as telemetry.
add_library(autochroma_run_telemetry STATIC run_telemetry.cpp run_telemetry_commands.cpp
                                            map_health_telemetry.cpp)
target_link_libraries(autochroma_run_telemetry
  PUBLIC autochroma_run autochroma_telemetry autochroma_robot_params autochroma_vision_wire
         autochroma_hal_linux
  PRIVATE autochroma_options)

# `run --record FILE` and `replay FILE` (issue 24): the run's sensor log
# through hal/log's recording and replaying robots, and what a replay needs
# besides the HAL's calls (the parameters, operator commands, the outcome).
add_library(autochroma_record STATIC run_record.cpp record_messages.cpp log_survey.cpp
  replay_hook.cpp replay_command.cpp)
target_link_libraries(autochroma_record
  PUBLIC autochroma_run autochroma_run_telemetry autochroma_hal_log autochroma_proto
  PRIVATE autochroma_robot_params autochroma_link autochroma_vision autochroma_vision_wire
          autochroma_world_file autochroma_options)
target_compile_definitions(autochroma_record PRIVATE AUTOCHROMA_VERSION="${PROJECT_VERSION}")

# `run --state-dir DIR`: the state directory kept through the run (issue 24,
# docs/state.md), and which directory a run keeps.
add_library(autochroma_state_keeper STATIC state_keeper.cpp run_state.cpp)
target_link_libraries(autochroma_state_keeper
  PUBLIC autochroma_run autochroma_state autochroma_robot_params autochroma_telemetry
  PRIVATE autochroma_options)

# The firmware's commands; the backends come from one of the two libraries below.
add_library(autochroma_firmware_commands STATIC run_command.cpp segment_command.cpp
  learn_command.cpp labelled_report.cpp)
target_link_libraries(autochroma_firmware_commands
  PUBLIC autochroma_run autochroma_run_telemetry autochroma_state_keeper autochroma_learning
         autochroma_image_io autochroma_robot_file autochroma_record
  PRIVATE autochroma_vision_wire autochroma_proto autochroma_options)

# Seed 001's free-space run on any RobotHal with an omni camera and a laser,
# and `freespace --telemetry URL`.
add_library(autochroma_freespace_run STATIC freespace_run.cpp)
target_link_libraries(autochroma_freespace_run
  PUBLIC autochroma_app_support autochroma_free_space_robot autochroma_proto
  PRIVATE autochroma_options)
add_library(autochroma_freespace_telemetry STATIC freespace_telemetry.cpp fused_map_message.cpp)
target_link_libraries(autochroma_freespace_telemetry
  PUBLIC autochroma_freespace_run autochroma_telemetry autochroma_robot_params autochroma_wire
         autochroma_hal_linux
  PRIVATE autochroma_options)

# Issue 28: the drive loop on any RobotHal (freespace/drive), and the signed
# MAVLink protocol that hands the free-space model to a camera-only robot.
add_library(autochroma_freespace_drive_run STATIC freespace_drive_run.cpp model_link.cpp)
target_link_libraries(autochroma_freespace_drive_run
  PUBLIC autochroma_freespace_drive autochroma_link autochroma_proto autochroma_hal
  PRIVATE autochroma_wire autochroma_options)

# The firmware as a systemd service (Type=notify, WatchdogSec): sd_notify
# from libsystemd, which is a no-op when no service manager started us.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(autochroma_service_notify STATIC service_notify.cpp)
target_include_directories(autochroma_service_notify PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_service_notify PRIVATE PkgConfig::SYSTEMD autochroma_options)
target_link_libraries(autochroma_firmware_commands PRIVATE autochroma_service_notify)

# `calibrate`: the camera's lens from chessboard photographs (firmware/calibration).
target_sources(autochroma_firmware_commands PRIVATE calibrate_command.cpp)
target_link_libraries(autochroma_firmware_commands PRIVATE autochroma_calibration)

# `devices`: a Dynamixel bus scan and a SCIP 2.0 laser's identity.
target_sources(autochroma_firmware_commands PRIVATE devices_command.cpp)
target_link_libraries(autochroma_firmware_commands PRIVATE autochroma_dynamixel autochroma_scip2)

add_library(autochroma_backends_none STATIC no_backends.cpp)
# A real robot from its description (`run --robot FILE`), in every build.
add_library(autochroma_robot_backend STATIC robot_backend.cpp)
target_link_libraries(autochroma_robot_backend
  PUBLIC autochroma_run autochroma_robot_file autochroma_hal_linux_robot
  PRIVATE autochroma_options)

target_link_libraries(autochroma_backends_none PRIVATE autochroma_run autochroma_robot_backend
                      autochroma_options)

# --- The simulator side (sim/): the sim HAL's runs, their ground truth and
# judging, and the lab's commands. Nothing above includes a header from it.
if(AUTOCHROMA_WITH_SIM OR AUTOCHROMA_BUILD_TESTS OR AUTOCHROMA_BUILD_BENCH)
  add_subdirectory(sim)
endif()

add_executable(autochroma main.cpp)
if(AUTOCHROMA_WITH_SIM)
  target_link_libraries(autochroma PRIVATE autochroma_firmware_commands autochroma_backends_sim
                        autochroma_options)
else()
  target_link_libraries(autochroma PRIVATE autochroma_firmware_commands autochroma_backends_none
                        autochroma_options)
endif()

# The package's firmware (installed as bin/autochroma) and the tests' proof.
if(AUTOCHROMA_WITH_SIM OR AUTOCHROMA_BUILD_TESTS)
  add_executable(autochroma-firmware-nosim main.cpp)
  target_link_libraries(autochroma-firmware-nosim PRIVATE autochroma_firmware_commands
                        autochroma_backends_none autochroma_options)
endif()
