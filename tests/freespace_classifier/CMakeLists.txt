# Seed 001's free-space classifiers. cv::ml::EM is the oracle for our EM.
find_package(OpenCVModules REQUIRED COMPONENTS core ml)
autochroma_test(freespace_classifier_tests
  SOURCES
    feature_space_test.cpp
    histogram_classifier_test.cpp
    gaussian_mixture_test.cpp
    em_fit_test.cpp
    em_pass_test.cpp
    em_opencv_oracle_test.cpp
    bic_test.cpp
    gmm_classifier_test.cpp
    lookup_table_test.cpp
    metrics_test.cpp
    threshold_sweep_test.cpp
    threshold_choice_test.cpp
    obstacle_model_test.cpp
    synthetic_pixels.cpp
  LIBS autochroma_freespace_classifier OpenCV::core OpenCV::ml)
