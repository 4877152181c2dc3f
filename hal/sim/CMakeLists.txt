# The simulator backend. For now: a synthetic field view with ground truth.
add_library(autochroma_sim synthetic_field.cpp)
target_include_directories(autochroma_sim PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(autochroma_sim PUBLIC autochroma_hal autochroma_util PRIVATE autochroma_options)
