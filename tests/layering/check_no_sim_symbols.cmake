# Fails unless BINARY (the firmware built without the simulator) has no symbol
# of the simulator or of the simulator-side judging, while WITH_SIM (the
# default build) has them: so the check is known to see such symbols at all.
# Run by ctest: cmake -DBINARY=... -DWITH_SIM=... -P check_no_sim_symbols.cmake
find_program(NM nm REQUIRED)
set(pattern "autochroma::sim::|autochroma::app::segmentationAccuracy|autochroma::app::localizationTest")

function(sim_symbols binary out)
  execute_process(COMMAND ${NM} -C ${binary} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm ${binary} failed (${rc})")
  endif()
  string(REGEX MATCHALL "[^\n]*(${pattern})[^\n]*" found "${symbols}")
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
