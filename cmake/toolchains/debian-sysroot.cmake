# The part of a cross toolchain file that both ARM targets share: Debian's
# cross compiler for AUTOCHROMA_CROSS_TRIPLET, the target's libraries from a
# sysroot made by scripts/setup-cross, and qemu-user to run what is built
# (docs/cross.md). The including file sets AUTOCHROMA_CROSS_TRIPLET,
# AUTOCHROMA_CROSS_ARCH (Debian's name), CMAKE_SYSTEM_PROCESSOR and
# AUTOCHROMA_CROSS_QEMU.
#
# The sysroot is /var/lib/autochroma-cross/TRIPLET unless AUTOCHROMA_SYSROOT
# (a cache variable, or the environment variable of that name) says otherwise.
set(CMAKE_SYSTEM_NAME Linux)

if(NOT AUTOCHROMA_SYSROOT)
  if(DEFINED ENV{AUTOCHROMA_SYSROOT})
    set(AUTOCHROMA_SYSROOT "$ENV{AUTOCHROMA_SYSROOT}")
  else()
    set(AUTOCHROMA_SYSROOT "/var/lib/autochroma-cross/${AUTOCHROMA_CROSS_TRIPLET}")
  endif()
endif()
set(AUTOCHROMA_SYSROOT "${AUTOCHROMA_SYSROOT}" CACHE PATH "The ${AUTOCHROMA_CROSS_ARCH} sysroot")
# try_compile projects read this file again; they get the same sysroot.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES AUTOCHROMA_SYSROOT)

# scripts/setup-cross writes the stamp last, so a sysroot without it is
# incomplete.
if(NOT EXISTS "${AUTOCHROMA_SYSROOT}/.autochroma-sysroot")
  message(FATAL_ERROR "No complete ${AUTOCHROMA_CROSS_ARCH} sysroot in ${AUTOCHROMA_SYSROOT}: "
                      "run scripts/setup-cross ${AUTOCHROMA_CROSS_ARCH} (or set AUTOCHROMA_SYSROOT)")
endif()

set(CMAKE_C_COMPILER ${AUTOCHROMA_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${AUTOCHROMA_CROSS_TRIPLET}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${AUTOCHROMA_CROSS_TRIPLET})
set(CMAKE_SYSROOT "${AUTOCHROMA_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH "${AUTOCHROMA_SYSROOT}")

# Programs are the host's (protoc above all: the host's 3.21.12 is the
# target's libprotobuf version); libraries, headers and packages the target's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The host's pkg-config reads only the target's .pc files, and prefixes the
# paths they give with the sysroot.
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${AUTOCHROMA_SYSROOT}")
set(ENV{PKG_CONFIG_LIBDIR}
    "${AUTOCHROMA_SYSROOT}/usr/lib/${AUTOCHROMA_CROSS_TRIPLET}/pkgconfig:${AUTOCHROMA_SYSROOT}/usr/share/pkgconfig")
unset(ENV{PKG_CONFIG_PATH})

# ctest (and add_test with a target) runs the binaries under qemu-user, with
# the sysroot's loader and libraries. binfmt_misc is not assumed.
set(CMAKE_CROSSCOMPILING_EMULATOR ${AUTOCHROMA_CROSS_QEMU} -L "${AUTOCHROMA_SYSROOT}")
