# 32-bit ARM Linux with hardware floating point (ARMv7 boards): Debian's armhf.
#   cmake --preset cross-armhf   (after scripts/setup-cross armhf)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(AUTOCHROMA_CROSS_TRIPLET arm-linux-gnueabihf)
set(AUTOCHROMA_CROSS_ARCH armhf)
set(AUTOCHROMA_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian-sysroot.cmake)
