# Warnings every target gets; errors unless AUTOCHROMA_WERROR is OFF.
add_library(autochroma_warnings INTERFACE)
target_compile_options(autochroma_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough -Wmissing-declarations -Wundef
  $<$<BOOL:${AUTOCHROMA_WERROR}>:-Werror>
  # GCC 12 reports false -Wrestrict / -Wstringop-overflow inside inlined
  # libstdc++ string and vector code at -O2/-O3 (GCC PR 105329, 106199). Real
  # overflows are caught by the ASan+UBSan build and the fuzzers instead.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-stringop-overflow>)

# Reproducible floating point: the fast and the reference colour-map paths must
# agree bit for bit, which fused multiply-adds chosen per loop would break.
add_library(autochroma_options INTERFACE)
target_compile_options(autochroma_options INTERFACE -ffp-contract=off)
target_link_libraries(autochroma_options INTERFACE autochroma_warnings)

# 64-bit file offsets on 32-bit targets (armhf, whose Debian default is 32):
# else a sensor log stops at 2 GiB (hal/log), and readdir() fails on an
# inode number or directory offset that does not fit in 32 bits.
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
  target_compile_definitions(autochroma_options INTERFACE _FILE_OFFSET_BITS=64)
endif()
