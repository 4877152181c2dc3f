add_library(autochroma_localization particle_filter.cpp observation_model.cpp)
target_include_directories(autochroma_localization PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_localization PUBLIC autochroma_hal autochroma_base
                      PRIVATE autochroma_options)
