cmake_minimum_required(VERSION 3.25)
project(autochroma VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Debian packages' version (packaging/packaging.cmake): the project's,
# with a Debian revision.
set(AUTOCHROMA_DEB_RELEASE 1 CACHE STRING "The Debian revision of the packages' version")
set(AUTOCHROMA_DEB_VERSION "${PROJECT_VERSION}-${AUTOCHROMA_DEB_RELEASE}")

option(AUTOCHROMA_WERROR "Treat warnings as errors" ON)
option(AUTOCHROMA_BUILD_TESTS "Build the GoogleTest suite" ON)
# The sanitizer build runs the unit tests only (make test-asan), so it need
# not build the binaries that only integration tests use.
option(AUTOCHROMA_BUILD_INTEGRATION_TESTS "Build the integration-only test binaries" ON)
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

# What an install holds, in three components that become the three Debian
# packages (packaging/packaging.cmake, docs/packaging.md):
#   firmware  autochroma: the firmware built without the simulator, its
#             OpenCV I/O plugin, the worlds, and the system files (unit, udev,
#             users, /etc/autochroma)
#   gs        autochroma-gs: the ground station and autochroma-flash
#   lab       autochroma-lab: the research tools, and autochroma-sim (the
#             firmware with the simulator built in, for runs on a laptop)
# The worlds are where the firmware looks for a relative --world that is not
# found from the working directory (firmware/app/data_path.cpp: share/autochroma/).
include(GNUInstallDirs)
if(AUTOCHROMA_WITH_SIM)
  install(PROGRAMS $<TARGET_FILE:autochroma-firmware-nosim> DESTINATION ${CMAKE_INSTALL_BINDIR}
          RENAME autochroma COMPONENT firmware)
  install(PROGRAMS $<TARGET_FILE:autochroma> DESTINATION ${CMAKE_INSTALL_BINDIR}
          RENAME autochroma-sim COMPONENT lab)
  # install(PROGRAMS) is not stripped by `--strip` (CPACK_STRIP_FILES) as
  # install(TARGETS) is: strip the two renamed builds the same way.
  foreach(pair "firmware;autochroma" "lab;autochroma-sim")
    list(GET pair 0 component)
    list(GET pair 1 program)
    install(CODE "if(CMAKE_INSTALL_DO_STRIP)
  execute_process(COMMAND \"${CMAKE_STRIP}\"
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/${program}\")
endif()" COMPONENT ${component})
  endforeach()
else()
  install(TARGETS autochroma RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT firmware)
endif()
install(TARGETS autochroma-gs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gs)
install(PROGRAMS scripts/autochroma-flash DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gs)
if(TARGET autochroma-lab)
  install(TARGETS autochroma-lab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lab)
endif()
install(DIRECTORY worlds DESTINATION ${CMAKE_INSTALL_DATADIR}/autochroma COMPONENT firmware)
include(packaging/packaging.cmake)
