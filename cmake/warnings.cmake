# Warnings every target gets; errors unless AUTOCHROMA_WERROR is OFF.
add_library(autochroma_warnings INTERFACE)
target_compile_options(autochroma_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough -Wmissing-declarations -Wundef
  $<$<BOOL:${AUTOCHROMA_WERROR}>:-Werror>)

# Reproducible floating point: the fast and the reference colour-map paths must
# agree bit for bit, which fused multiply-adds chosen per loop would break.
add_library(autochroma_options INTERFACE)
target_compile_options(autochroma_options INTERFACE -ffp-contract=off)
target_link_libraries(autochroma_options INTERFACE autochroma_warnings)
