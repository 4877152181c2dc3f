# Fails if BINARY links OpenCV's imgcodecs or videoio directly (DT_NEEDED):
# they come with ~240 shared libraries and ~50 MB of resident memory, and
# belong in the OpenCV I/O plugin, loaded on first use (hal/opencv_io).
#   cmake -DBINARY=... -P check_no_codec_libs.cmake
find_program(READELF readelf REQUIRED)
execute_process(COMMAND ${READELF} -d ${BINARY} OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "readelf -d ${BINARY} failed (${rc})")
endif()
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${dynamic}")
list(LENGTH needed count)
if(count EQUAL 0)
  message(FATAL_ERROR "${BINARY}: no NEEDED entries read; the check cannot see them")
endif()
foreach(line IN LISTS needed)
  if(line MATCHES "libopencv_(imgcodecs|videoio)")
    message(FATAL_ERROR "${BINARY} links ${CMAKE_MATCH_0} directly: ${line}")
  endif()
endforeach()
message(STATUS "${BINARY}: ${count} libraries, neither imgcodecs nor videoio")
