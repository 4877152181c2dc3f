# Monte Carlo localisation. The field it keeps its particles on is the world
# model's (planning/world_model.hpp, header-only), not planning's code.
add_library(autochroma_localization particle_filter.cpp observation_model.cpp)
target_include_directories(autochroma_localization PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_localization PUBLIC autochroma_world_model autochroma_hal
                      autochroma_base PRIVATE autochroma_options)
