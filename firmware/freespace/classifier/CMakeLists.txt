# Seed 001's free-space pixel classifiers: histogram (eqs. 4-5) and Gaussian
# mixture (eqs. 6-7), the lookup tables they compile to, and the F-measure
# tools (eqs. 9-11) that pick their threshold. Eigen only: OpenCV is an oracle
# and a baseline in tests/freespace_classifier and bench/, never linked here.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(autochroma_freespace_classifier STATIC
  feature_space.cpp
  threshold.cpp
  histogram_classifier.cpp
  gaussian_mixture.cpp
  log_sum_exp.cpp
  kmeans_init.cpp
  em_pass.cpp
  em_mstep.cpp
  em_extrapolation.cpp
  em_restart.cpp
  em_fit.cpp
  bic.cpp
  gmm_classifier.cpp
  pixel_classifier.cpp
  lookup_table.cpp
  metrics.cpp
  threshold_sweep.cpp
  threshold_choice.cpp
  obstacle_model.cpp)
target_include_directories(autochroma_freespace_classifier PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_freespace_classifier
  PUBLIC autochroma_hal autochroma_base Eigen3::Eigen
  PRIVATE autochroma_options)
