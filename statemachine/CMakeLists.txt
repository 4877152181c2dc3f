# The generic HSM engine. The machine is a template on its context, so most of
# it is in headers; the table validation, the precomputed routes and the
# diagram writers do not depend on the context and are compiled once here.
add_library(autochroma_hsm STATIC hsm/topology.cpp hsm/diagram.cpp)
target_include_directories(autochroma_hsm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(autochroma_hsm PUBLIC autochroma_hal PRIVATE autochroma_options)
