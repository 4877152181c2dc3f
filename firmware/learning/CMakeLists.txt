# Learning one colour (Algorithm 2, the Gaussian or histogram of lines 10-16)
# and the ledger of every colour's model and record while Algorithm 1 runs.
# The hand-labelled map from labelled frames, its one-colour baselines and
# their leave-one-image-out scoring (docs/real_pixels.md).
# The map-health monitor (issue 27) and the draws of a model that are its
# reference for a restored colour.
add_library(autochroma_learning binned_divergence.cpp goodness_of_fit.cpp map_health.cpp
  color_learner.cpp color_ledger.cpp labelled_learning.cpp threshold_baselines.cpp
  labelled_evaluation.cpp model_draws.cpp)
target_include_directories(autochroma_learning PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_learning PUBLIC autochroma_vision PRIVATE autochroma_options)
