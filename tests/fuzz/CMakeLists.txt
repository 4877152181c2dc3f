# libFuzzer targets, one per parser of outside input. Each also runs as a ctest
# entry for a bounded time from a fixed seed, so CI fuzzes every build.
set(AUTOCHROMA_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz target runs under ctest")

function(autochroma_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${F_LIBS} autochroma_options)
  # New inputs go to the build tree (first directory); the checked-in seeds are read only.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${name}
           COMMAND ${name} -seed=1 -max_total_time=${AUTOCHROMA_FUZZ_SECONDS} -rss_limit_mb=2048
                   -print_final_stats=1 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

autochroma_fuzzer(fuzz_color_map_file SOURCES fuzz_color_map_file.cpp LIBS autochroma_vision)
autochroma_fuzzer(fuzz_world_file SOURCES fuzz_world_file.cpp LIBS autochroma_world_file)
autochroma_fuzzer(fuzz_mavlink_parser SOURCES fuzz_mavlink_parser.cpp LIBS autochroma_link)
autochroma_fuzzer(fuzz_tunnel_reassembly SOURCES fuzz_tunnel_reassembly.cpp LIBS autochroma_link)
autochroma_fuzzer(fuzz_freespace_model SOURCES fuzz_freespace_model.cpp
                  LIBS autochroma_freespace_trainer)
autochroma_fuzzer(fuzz_sensor_log SOURCES fuzz_sensor_log.cpp LIBS autochroma_hal_log)
autochroma_fuzzer(fuzz_state_files SOURCES fuzz_state_files.cpp LIBS autochroma_state)
autochroma_fuzzer(fuzz_dynamixel_status SOURCES fuzz_dynamixel_status.cpp LIBS autochroma_dynamixel)
autochroma_fuzzer(fuzz_dynamixel_instruction SOURCES fuzz_dynamixel_instruction.cpp
                  LIBS autochroma_dynamixel_emulator)
autochroma_fuzzer(fuzz_scip2_response SOURCES fuzz_scip2_response.cpp LIBS autochroma_scip2)
autochroma_fuzzer(fuzz_telemetry_pictures SOURCES fuzz_telemetry_pictures.cpp LIBS autochroma_wire)
