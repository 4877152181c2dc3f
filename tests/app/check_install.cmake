# An installed firmware finds its worlds from any working directory: installs
# the build into a fresh root (DESTDIR, prefix /usr, as the packages do: the
# system files' absolute paths land in the root too), then runs
# `usr/bin/autochroma-sim run --world worlds/lab.textproto` from an empty
# directory outside the source tree, so only the install's share/autochroma/
# can supply the world.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -P check_install.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/elsewhere)
set(ENV{DESTDIR} ${WORK_DIR}/root)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix /usr
                OUTPUT_QUIET RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${err}")
endif()
if(NOT EXISTS ${WORK_DIR}/root/usr/share/autochroma/worlds/lab.textproto)
  message(FATAL_ERROR "the install has no usr/share/autochroma/worlds/lab.textproto")
endif()
execute_process(
  COMMAND ${WORK_DIR}/root/usr/bin/autochroma-sim run --world worlds/lab.textproto --max-time 1
          --skip-localization --out ${WORK_DIR}/out
  WORKING_DIRECTORY ${WORK_DIR}/elsewhere
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed autochroma-sim did not find its world (exit ${rc}):\n${err}")
endif()
if(NOT EXISTS ${WORK_DIR}/out/colormap.bin)
  message(FATAL_ERROR "the installed run wrote no colormap.bin:\n${out}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "the installed autochroma found worlds/lab.textproto from another directory")
