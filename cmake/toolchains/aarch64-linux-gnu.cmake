# 64-bit ARM Linux (Raspberry Pi 4/5, Jetson): Debian's arm64.
#   cmake --preset cross-arm64   (after scripts/setup-cross arm64)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(AUTOCHROMA_CROSS_TRIPLET aarch64-linux-gnu)
set(AUTOCHROMA_CROSS_ARCH arm64)
set(AUTOCHROMA_CROSS_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/debian-sysroot.cmake)
