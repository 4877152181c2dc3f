# Fails unless BINARY (the firmware built without the simulator) has no symbol
# of the simulator or of the simulator-side judging, while WITH_SIM (the
# default build) has them: so the check is known to see such symbols at all.
# Run by ctest: cmake -DBINARY=... -DWITH_SIM=... -P check_no_sim_symbols.cmake
find_program(NM nm REQUIRED)
set(pattern "autochroma::sim::|autochroma::app::segmentationAccuracy|autochroma::app::localizationTest")

function(sim_symbols binary out)
  # grep, not string(REGEX) over nm's whole output: that took CMake two
  # minutes on the firmware's 60 MB of symbols.
  find_program(GREP grep REQUIRED)
  execute_process(COMMAND ${NM} -C ${binary} COMMAND ${GREP} -E "${pattern}"
                  OUTPUT_VARIABLE symbols RESULTS_VARIABLE rcs)
  list(GET rcs 0 nm_rc)
  list(GET rcs 1 grep_rc)
  if(NOT nm_rc EQUAL 0 OR grep_rc GREATER 1)
    message(FATAL_ERROR "nm ${binary} | grep failed (${rcs})")
  endif()
  string(REGEX MATCHALL "[^\n]+" found "${symbols}")
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

sim_symbols(${WITH_SIM} with_sim)
list(LENGTH with_sim with_count)
if(with_count EQUAL 0)
  message(FATAL_ERROR "${WITH_SIM} shows no simulator symbol: the check cannot see them")
endif()
sim_symbols(${BINARY} without_sim)
list(LENGTH without_sim count)
if(NOT count EQUAL 0)
  list(SUBLIST without_sim 0 5 first)
  message(FATAL_ERROR "${BINARY} links ${count} simulator symbols, e.g.:\n${first}")
endif()
message(STATUS "${BINARY}: no simulator symbol (${WITH_SIM} has ${with_count})")
