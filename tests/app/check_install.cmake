# An installed firmware finds its worlds from any working directory: installs
# the build into a fresh prefix, then runs `bin/autochroma run --world
# worlds/lab.textproto` from an empty directory outside the source tree, so
# only the install's share/autochroma/ can supply the world.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -P check_install.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/elsewhere)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                OUTPUT_QUIET RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${err}")
endif()
if(NOT EXISTS ${WORK_DIR}/prefix/share/autochroma/worlds/lab.textproto)
  message(FATAL_ERROR "the install has no share/autochroma/worlds/lab.textproto")
endif()
execute_process(
  COMMAND ${WORK_DIR}/prefix/bin/autochroma run --world worlds/lab.textproto --max-time 1
          --skip-localization --out ${WORK_DIR}/out
  WORKING_DIRECTORY ${WORK_DIR}/elsewhere
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed autochroma did not find its world (exit ${rc}):\n${err}")
endif()
if(NOT EXISTS ${WORK_DIR}/out/colormap.bin)
  message(FATAL_ERROR "the installed run wrote no colormap.bin:\n${out}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "the installed autochroma found worlds/lab.textproto from another directory")
