add_library(autochroma_app_support STATIC cli_args.cpp)
target_include_directories(autochroma_app_support PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_app_support PUBLIC autochroma_base PRIVATE autochroma_options)

# A learning run in the simulator and its evaluation: what `run` and
# `experiment` share, and what the integration tests drive.
add_library(autochroma_run STATIC learning_run.cpp evaluation.cpp localization_test.cpp
                                  run_report.cpp run_trace.cpp experiment_tables.cpp)
target_link_libraries(autochroma_run
  PUBLIC autochroma_app_support autochroma_color_learning_robot autochroma_sim
         autochroma_world_file autochroma_proto autochroma_perception
         autochroma_image_io
  PRIVATE autochroma_options)

# The robot's parameters: the wire's specs bound by name to the fields of
# both runs (colour learning and free space), which is why it is app-level.
add_library(autochroma_robot_params STATIC robot_params.cpp)
target_link_libraries(autochroma_robot_params
  PUBLIC autochroma_telemetry autochroma_wire autochroma_color_learning_robot
         autochroma_freespace_trainer
  PRIVATE autochroma_options)

# `run --telemetry URL`: the run streamed over a byte link (issue 5).
add_library(autochroma_run_telemetry STATIC run_telemetry.cpp)
target_link_libraries(autochroma_run_telemetry
  PUBLIC autochroma_run autochroma_telemetry autochroma_robot_params autochroma_vision_wire
         autochroma_hal_linux
  PRIVATE autochroma_options)

# `freespace` and `experiment freespace`: seed 001 in the simulator (issue 7).
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)
add_library(autochroma_freespace_run STATIC freespace_run.cpp freespace_report.cpp
                                            freespace_pictures.cpp freespace_sweep.cpp
                                            freespace_plots.cpp freespace_experiment.cpp)
target_link_libraries(autochroma_freespace_run
  PUBLIC autochroma_app_support autochroma_free_space_robot autochroma_sim
         autochroma_world_file autochroma_image_io
  PRIVATE OpenCV::imgproc autochroma_options)

# `freespace --telemetry URL`.
add_library(autochroma_freespace_telemetry STATIC freespace_telemetry.cpp)
target_link_libraries(autochroma_freespace_telemetry
  PUBLIC autochroma_freespace_run autochroma_telemetry autochroma_robot_params autochroma_wire
         autochroma_hal_linux
  PRIVATE autochroma_options)

find_package(Threads REQUIRED)  # experiment --jobs
add_executable(autochroma main.cpp vision_demo.cpp segment_command.cpp render_command.cpp
                          run_command.cpp experiment_command.cpp freespace_command.cpp)
target_link_libraries(autochroma PRIVATE autochroma_app_support autochroma_run
                      autochroma_freespace_run autochroma_freespace_telemetry
                      autochroma_run_telemetry autochroma_learning
                      autochroma_image_io autochroma_sim autochroma_world_file
                      Threads::Threads autochroma_options)
