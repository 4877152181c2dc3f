# The base layer, below everything: Expected (errors as values), the seeded
# Random, CRC-32 and atomic file writes. It uses nothing of the project, so
# hal/ and proto/ may depend on it without reaching into firmware/.
add_library(autochroma_base STATIC src/crc32.cpp src/atomic_file.cpp)
target_include_directories(autochroma_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(autochroma_base PRIVATE autochroma_options)

# The headers alone (Expected), for code that cannot link the static library:
# the OpenCV I/O plugin, a shared object.
add_library(autochroma_base_headers INTERFACE)
target_include_directories(autochroma_base_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
