# The simulator side of the app layer: a learning or free-space run on the
# simulated robots, what only the simulator knows (the true pose, ground
# truth) and how a run is judged with it; the sim backend of `autochroma run`;
# and autochroma-lab, the research tools (experiments, render, vision-demo).
add_library(autochroma_sim_run STATIC sim_learning_run.cpp sim_run_backend.cpp evaluation.cpp
                                      localization_test.cpp run_report.cpp run_trace.cpp)
target_link_libraries(autochroma_sim_run
  PUBLIC autochroma_run autochroma_sim autochroma_perception autochroma_image_io autochroma_hal_linux
  PRIVATE autochroma_options)

# `freespace` and `experiment freespace`: seed 001 in the simulator (issue 7).
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)
add_library(autochroma_sim_freespace STATIC sim_freespace_run.cpp freespace_report.cpp
                                            freespace_pictures.cpp freespace_sweep.cpp
                                            freespace_plots.cpp freespace_experiment.cpp
                                            freespace_automatic.cpp freespace_automatic_tables.cpp
                                            plot_canvas.cpp freespace_constancy_trial.cpp
                                            freespace_constancy_tables.cpp freespace_shard.cpp
                                            freespace_constancy_shard.cpp)
target_link_libraries(autochroma_sim_freespace
  PUBLIC autochroma_freespace_run autochroma_sim autochroma_world_file autochroma_image_io
         autochroma_run autochroma_hal_hil
  PRIVATE OpenCV::imgproc autochroma_experiment_tables autochroma_options)

add_library(autochroma_backends_sim STATIC sim_backends.cpp freespace_command.cpp
                                           hil_run_backend.cpp)
target_link_libraries(autochroma_backends_sim
  PUBLIC autochroma_sim_run autochroma_sim_freespace autochroma_freespace_telemetry
         autochroma_robot_backend autochroma_hal_hil autochroma_robot_file
  PRIVATE autochroma_options)

# Issue 28, item 5: drive trials on the simulated wheeled robot (routes,
# truth, reports, pictures), and the commands freespace-share and
# freespace-drive (registered in sim_backends.cpp).
add_library(autochroma_sim_freespace_drive STATIC sim_freespace_drive.cpp freespace_drive_report.cpp
                                                  freespace_drive_picture.cpp model_wait.cpp
                                                  freespace_drive_shard.cpp)
target_link_libraries(autochroma_sim_freespace_drive
  PUBLIC autochroma_freespace_drive_run autochroma_sim autochroma_world_file
  PRIVATE autochroma_sim_freespace autochroma_hal_linux autochroma_run OpenCV::imgproc
          autochroma_experiment_tables autochroma_options)
target_sources(autochroma_backends_sim PRIVATE freespace_drive_command.cpp freespace_share_command.cpp)
target_link_libraries(autochroma_backends_sim PRIVATE autochroma_sim_freespace_drive)

# The experiments' tables, apart so that tests check their arithmetic.
add_library(autochroma_experiment_tables STATIC experiment_tables.cpp camera_ablation_tables.cpp
                                                generalisation_tables.cpp test_lighting.cpp
                                                experiment_filters.cpp illumination_tables.cpp
                                                experiment_record.cpp experiment_shard.cpp
                                                experiment_row_record.cpp experiment_row_plan.cpp
                                                illumination_shard.cpp)
target_link_libraries(autochroma_experiment_tables PUBLIC autochroma_sim_run
                      PRIVATE autochroma_world_file autochroma_options)

# One trial of `experiment illumination` (issue 27): learning, then work
# under a lighting schedule, as a time series; apart so that a test runs one.
add_library(autochroma_illumination_trial STATIC illumination_trial.cpp)
target_link_libraries(autochroma_illumination_trial PUBLIC autochroma_sim_run
                      PRIVATE autochroma_options)

find_package(Threads REQUIRED)  # experiment --jobs
add_executable(autochroma-lab lab_main.cpp experiment_command.cpp experiment_runs.cpp
                              camera_ablation_experiment.cpp generalisation_experiment.cpp
                              illumination_experiment.cpp illumination_plot.cpp
                              render_command.cpp vision_demo.cpp emulate_command.cpp
                              freespace_constancy.cpp experiment_shard_command.cpp)
target_link_libraries(autochroma-lab PRIVATE autochroma_app_support autochroma_sim_run
                      autochroma_illumination_trial
                      autochroma_experiment_tables autochroma_sim_freespace
                      autochroma_learning autochroma_image_io autochroma_sim
                      autochroma_world_file autochroma_dynamixel_emulator
                      autochroma_scip2_emulator autochroma_hal_emulators autochroma_run
                      Threads::Threads OpenCV::imgproc autochroma_options)
# Beside autochroma, where the README and the Makefile say it is.
set_target_properties(autochroma-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                ${CMAKE_CURRENT_BINARY_DIR}/..)

# `experiment freespace-drive` (issue 28): in the lab, beside the others.
target_sources(autochroma-lab PRIVATE freespace_drive_experiment.cpp)
target_link_libraries(autochroma-lab PRIVATE autochroma_sim_freespace_drive)
