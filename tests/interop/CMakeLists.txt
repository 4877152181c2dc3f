# node-mavlink, an independent MAVLink implementation, against ours (issue 29,
# docs/telemetry.md "Interoperability"): a sim run's .tlog and a live UDP run
# decoded by both, frame by frame, node-mavlink's encoding of a ground
# station's messages acted on by the firmware, and node-mavlink behind the
# ground station's --forward. node-mavlink is pinned by
# package-lock.json here and installed by scripts/setup-deps (npm ci).
#
# interop_frame_dump writes every frame our parser accepts as JSON lines; the
# Node scripts run the firmware, decode with node-mavlink and compare.
add_executable(interop_frame_dump frame_dump.cpp)
target_link_libraries(interop_frame_dump PRIVATE autochroma_link autochroma_options)

find_program(AUTOCHROMA_NODE NAMES node nodejs DOC "Node.js, for the node-mavlink interop tests")
set(interop_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(interop_args --firmware $<TARGET_FILE:autochroma> --dump $<TARGET_FILE:interop_frame_dump>
    --world ${PROJECT_SOURCE_DIR}/worlds/lab.textproto)
if(AUTOCHROMA_NODE)
  set(interop_node ${AUTOCHROMA_NODE})
else()
  # Configured without Node: the tests exist and fail, saying why.
  set(interop_node ${CMAKE_COMMAND} -DWHAT=node -P ${CMAKE_CURRENT_SOURCE_DIR}/missing.cmake --)
endif()

# The whole lab, learnt to Done (about 5 s), streamed into a .tlog.
add_test(NAME interop_node_mavlink_decodes_the_tlog
  COMMAND ${interop_node} ${CMAKE_CURRENT_SOURCE_DIR}/tlog_decode_test.js ${interop_args}
          --work ${interop_work}/tlog)
# node-mavlink as the ground station of a live run (--realtime) over UDP.
add_test(NAME interop_node_mavlink_ground_station_live_udp
  COMMAND ${interop_node} ${CMAKE_CURRENT_SOURCE_DIR}/live_udp_test.js ${interop_args}
          --work ${interop_work}/live)
# node-mavlink as a third-party tool (system 240) behind autochroma-gs --forward:
# the robot's frames byte for byte, and its commands and parameter requests
# routed to the robot and answered back (about 3 s).
add_test(NAME interop_node_mavlink_through_the_ground_station_forward
  COMMAND ${interop_node} ${CMAKE_CURRENT_SOURCE_DIR}/forward_test.js ${interop_args}
          --gs $<TARGET_FILE:autochroma-gs> --work ${interop_work}/forward)
set_tests_properties(interop_node_mavlink_decodes_the_tlog
  interop_node_mavlink_ground_station_live_udp
  interop_node_mavlink_through_the_ground_station_forward PROPERTIES LABELS "integration;interop" TIMEOUT 180)
