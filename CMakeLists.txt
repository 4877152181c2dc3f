cmake_minimum_required(VERSION 3.25)
project(autochroma VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AUTOCHROMA_WERROR "Treat warnings as errors" ON)
option(AUTOCHROMA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AUTOCHROMA_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(AUTOCHROMA_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(AUTOCHROMA_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

if(AUTOCHROMA_SANITIZE)
  add_compile_options(-fsanitize=${AUTOCHROMA_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${AUTOCHROMA_SANITIZE})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
# Coverage feedback for libFuzzer in every library the fuzz targets link, not
# only in the targets' own sources; the targets add -fsanitize=fuzzer to link.
if(AUTOCHROMA_BUILD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/warnings.cmake)

add_subdirectory(base)
add_subdirectory(proto)
add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(statemachine)
add_subdirectory(statemachine/color_learning)
add_subdirectory(statemachine/free_space)
add_subdirectory(firmware/app)
add_subdirectory(groundstation)

if(AUTOCHROMA_BUILD_TESTS OR AUTOCHROMA_BUILD_FUZZ)
  enable_testing()
endif()
if(AUTOCHROMA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(AUTOCHROMA_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(AUTOCHROMA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# What an install holds: the binaries, and the worlds where the firmware looks
# for a relative --world when it is not found from the working directory
# (firmware/app/data_path.cpp: share/autochroma/).
include(GNUInstallDirs)
install(TARGETS autochroma autochroma-gs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET autochroma-lab)
  install(TARGETS autochroma-lab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY worlds DESTINATION ${CMAKE_INSTALL_DATADIR}/autochroma)
