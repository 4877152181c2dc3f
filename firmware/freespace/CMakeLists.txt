# Seed 001's free space: the bird-eye view of the omnidirectional image, the
# laser's occupancy grid and the labels it gives the bird-eye pixels.
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc)
add_library(autochroma_freespace bird_eye.cpp occupancy_grid.cpp laser_labeler.cpp scan_history.cpp
                                 scan_match_field.cpp scan_match.cpp scan_match_map.cpp)
target_include_directories(autochroma_freespace PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_freespace PUBLIC autochroma_hal autochroma_base OpenCV::core
                      PRIVATE OpenCV::imgproc autochroma_options)
# Classified views fused into one map (issue 28): part of the same library.
target_sources(autochroma_freespace PRIVATE fused_map.cpp)

# Training and scoring the classifiers on labelled views, choosing their settings by
# cross-validation, colour constancy, and their model message.
add_library(autochroma_freespace_trainer trainer.cpp classifier_message.cpp model_file.cpp model_selection.cpp
            model_selection_folds.cpp colour_constancy.cpp)
target_link_libraries(autochroma_freespace_trainer
  PUBLIC autochroma_freespace autochroma_freespace_classifier autochroma_proto OpenCV::core
  PRIVATE autochroma_options)
