# Byte order and alignment, tested (docs/cross.md): the colour map and the
# state directory that each architecture wrote (testdata/portability/ARCH/)
# load on every architecture, and every one writes the same bytes.
autochroma_test(portability_tests
  SOURCES color_map_portability_test.cpp state_portability_test.cpp
  LIBS autochroma_state autochroma_vision)
target_compile_definitions(portability_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Writes this architecture's golden files: portability_golden_writer testdata/portability
add_executable(portability_golden_writer portability_golden_writer.cpp)
target_include_directories(portability_golden_writer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(portability_golden_writer PRIVATE autochroma_state autochroma_vision
                      autochroma_options)
add_dependencies(autochroma_arm_tests portability_golden_writer)
