# The layering test: dependencies point one way,
#   app -> statemachine -> firmware modules -> hal/proto -> base,
# and the ground station uses only the wire (proto/), hal/linux's links, vision
# and base. Two checks, both on the real build:
#  1. the target graph, as `cmake --graphviz` reads it off a fresh configure:
#     every edge between our targets goes down or sideways, never up; only the
#     app layer and the ground station link a HAL backend (sim, linux);
#  2. the includes: a source that includes another module's header ("planning/
#     ...") belongs to a target that links (directly or not) one of that
#     module's targets, so no module leans on a header it does not link.
# Every target must be in the layer table below, so a new one is placed on
# purpose. MODE=diagram writes the graph as Mermaid into docs/architecture.md
# instead (make diagrams). INJECT="from->to" adds a fake edge: the test of the
# test, which must fail.
#
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... [-DMODE=check|diagram] [-DINJECT=a->b]
#         -P check_layers.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT MODE)
  set(MODE check)
endif()

# --- The layers (rank: higher may use lower).
set(layer_base autochroma_base autochroma_base_headers)
set(layer_halproto autochroma_hal autochroma_proto autochroma_link autochroma_wire
    autochroma_sim autochroma_hal_linux autochroma_hal_linux_camera autochroma_hal_linux_robot
    autochroma_hal_log autochroma_opencv_io autochroma-opencv-io
    autochroma_dynamixel autochroma_scip2 autochroma_hal_emulators autochroma_dynamixel_emulator
    autochroma_scip2_emulator autochroma_hal_hil)
set(layer_firmware autochroma_vision autochroma_image_io autochroma_learning autochroma_planning
    autochroma_world_model autochroma_candidate_tracking autochroma_geometric_recovery
    autochroma_world_file autochroma_world autochroma_robot_file autochroma_localization autochroma_perception
    autochroma_vision_wire autochroma_telemetry autochroma_state autochroma_freespace
    autochroma_freespace_trainer autochroma_freespace_classifier autochroma_freespace_drive
    autochroma_calibration)
set(layer_statemachine autochroma_hsm autochroma_color_learning autochroma_color_learning_robot
    autochroma_free_space autochroma_free_space_robot)
set(layer_app autochroma autochroma-lab autochroma-firmware-nosim autochroma_app_support
    autochroma_run autochroma_run_telemetry autochroma_record autochroma_firmware_commands
    autochroma_service_notify
    autochroma_robot_backend
    autochroma_backends_none autochroma_backends_sim autochroma_sim_run autochroma_freespace_run
    autochroma_sim_freespace autochroma_freespace_drive_run autochroma_sim_freespace_drive
    autochroma_freespace_telemetry autochroma_experiment_tables autochroma_illumination_trial autochroma_robot_params
    autochroma_state_keeper)
set(layer_groundstation autochroma-gs autochroma_gs_core)
# Build settings, not code.
set(ignored autochroma_options autochroma_warnings)
# HAL backends: only the app layer and the ground station choose one.
set(backends autochroma_sim autochroma_hal_linux autochroma_hal_linux_camera autochroma_hal_linux_robot
    autochroma_dynamixel autochroma_scip2 autochroma_hal_emulators autochroma_dynamixel_emulator
    autochroma_scip2_emulator autochroma_hal_hil)
# What the ground station may link besides itself.
set(gs_allowed autochroma_base autochroma_hal autochroma_proto autochroma_link autochroma_wire
    autochroma_hal_linux autochroma_vision autochroma_vision_wire autochroma_image_io
    autochroma_opencv_io autochroma-opencv-io)

set(rank_names base halproto firmware statemachine app groundstation)
set(index 0)
foreach(name IN LISTS rank_names)
  foreach(t IN LISTS layer_${name})
    set(rank_${t} ${index})
    set(layername_${t} ${name})
  endforeach()
  math(EXPR index "${index} + 1")
endforeach()

# --- The graph.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -G Ninja
          -DAUTOCHROMA_BUILD_TESTS=OFF -DAUTOCHROMA_BUILD_BENCH=OFF -DAUTOCHROMA_BUILD_FUZZ=OFF
          --graphviz=${WORK_DIR}/targets.dot
  OUTPUT_QUIET RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring ${SOURCE_DIR} for its graph failed:\n${err}")
endif()
file(STRINGS ${WORK_DIR}/targets.dot edge_lines REGEX "// autochroma[^ ]* -> autochroma")
set(edges "")
set(targets "")
foreach(line IN LISTS edge_lines)
  string(REGEX REPLACE ".*// ([^ ]+) -> ([^ ]+)$" "\\1;\\2" pair "${line}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  if(from IN_LIST ignored OR to IN_LIST ignored)
    continue()
  endif()
  list(APPEND edges "${from}>${to}")
  list(APPEND targets ${from} ${to})
endforeach()
file(STRINGS ${WORK_DIR}/targets.dot node_lines REGEX "label = \"autochroma[^\"]*\"")
foreach(line IN LISTS node_lines)
  string(REGEX REPLACE ".*label = \"([^\"]+)\".*" "\\1" t "${line}")
  if(NOT t IN_LIST ignored)
    list(APPEND targets ${t})
  endif()
endforeach()
if(INJECT)
  string(REPLACE "->" ">" injected "${INJECT}")
  list(APPEND edges "${injected}")
endif()
list(REMOVE_DUPLICATES edges)
list(REMOVE_DUPLICATES targets)
list(SORT targets)

set(problems "")
foreach(t IN LISTS targets)
  if(NOT DEFINED rank_${t})
    list(APPEND problems "target ${t} is in no layer: add it to tests/layering/check_layers.cmake")
  endif()
endforeach()

foreach(e IN LISTS edges)
  string(REPLACE ">" ";" pair "${e}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  list(APPEND deps_${from} ${to})
endforeach()

if(MODE STREQUAL "diagram")
  set(mmd "```mermaid\nflowchart TD\n")
  foreach(name IN ITEMS app groundstation statemachine firmware halproto base)
    string(APPEND mmd "  subgraph ${name}\n")
    foreach(t IN LISTS targets)
      if("${layername_${t}}" STREQUAL "${name}")
        string(REPLACE "-" "_" id "${t}")
        string(APPEND mmd "    ${id}[\"${t}\"]\n")
      endif()
    endforeach()
    string(APPEND mmd "  end\n")
  endforeach()
  foreach(e IN LISTS edges)
    string(REPLACE ">" ";" pair "${e}")
    list(GET pair 0 from)
    list(GET pair 1 to)
    string(REPLACE "-" "_" from "${from}")
    string(REPLACE "-" "_" to "${to}")
    string(APPEND mmd "  ${from} --> ${to}\n")
  endforeach()
  string(APPEND mmd "```\n")
  set(doc ${SOURCE_DIR}/docs/architecture.md)
  file(READ ${doc} text)
  string(FIND "${text}" "<!-- targets:begin -->" begin)
  string(FIND "${text}" "<!-- targets:end -->" end)
  if(begin EQUAL -1 OR end EQUAL -1)
    message(FATAL_ERROR "${doc}: no <!-- targets:begin --> ... <!-- targets:end --> block")
  endif()
  string(LENGTH "<!-- targets:begin -->" marker)
  math(EXPR head_len "${begin} + ${marker}")
  string(SUBSTRING "${text}" 0 ${head_len} head)
  string(SUBSTRING "${text}" ${end} -1 tail)
  file(WRITE ${doc} "${head}\n${mmd}${tail}")
  message(STATUS "wrote the target graph into ${doc}")
  return()
endif()

# --- Check 1: edges go down or sideways.
foreach(e IN LISTS edges)
  string(REPLACE ">" ";" pair "${e}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  if(NOT DEFINED rank_${from} OR NOT DEFINED rank_${to})
    continue()
  endif()
  set(lf ${layername_${from}})
  set(lt ${layername_${to}})
  if(lf STREQUAL "groundstation")
    if(NOT lt STREQUAL "groundstation" AND NOT to IN_LIST gs_allowed)
      list(APPEND problems "${from} -> ${to}: the ground station uses only the wire, links and vision")
    endif()
  elseif(lt STREQUAL "groundstation")
    list(APPEND problems "${from} -> ${to}: nothing depends on the ground station")
  elseif(${rank_${to}} GREATER ${rank_${from}})
    list(APPEND problems "${from} (${lf}) -> ${to} (${lt}): a dependency points up")
  endif()
  if(to IN_LIST backends AND NOT lf MATCHES "^(app|groundstation)$" AND NOT from IN_LIST backends)
    list(APPEND problems "${from} (${lf}) -> ${to}: only the app layer chooses a HAL backend")
  endif()
endforeach()

# --- Check 2: includes match links. A header's folder -> the targets that hold it.
set(module_base autochroma_base)
set(module_hal autochroma_hal)
set(module_sim autochroma_sim)
set(module_linux autochroma_hal_linux autochroma_hal_linux_camera autochroma_hal_linux_robot
    autochroma_dynamixel autochroma_scip2)
set(module_emulators autochroma_hal_emulators autochroma_dynamixel_emulator
    autochroma_scip2_emulator)
set(module_hil autochroma_hal_hil)
set(module_link autochroma_link)
set(module_opencv_io autochroma_opencv_io autochroma-opencv-io)
set(module_wire autochroma_wire)
set(module_vision autochroma_vision autochroma_image_io autochroma_vision_wire)
set(module_learning autochroma_learning)
set(module_planning autochroma_planning autochroma_world_model)
set(module_world autochroma_world autochroma_world_file)
set(module_robot autochroma_robot_file)
set(module_calibration autochroma_calibration)
set(module_localization autochroma_localization)
set(module_perception autochroma_perception autochroma_candidate_tracking autochroma_geometric_recovery)
set(module_telemetry autochroma_telemetry)
set(module_freespace autochroma_freespace autochroma_freespace_trainer
    autochroma_freespace_classifier autochroma_freespace_drive)
set(module_hsm autochroma_hsm)
set(module_color_learning autochroma_color_learning autochroma_color_learning_robot)
set(module_free_space autochroma_free_space autochroma_free_space_robot)
# A source folder -> the targets built from it.
set(folders base hal/sim hal/linux proto/link firmware/vision firmware/learning firmware/planning
    firmware/localization firmware/perception firmware/telemetry firmware/freespace
    statemachine/hsm statemachine/color_learning statemachine/free_space groundstation)
set(owners_base autochroma_base)
set(owners_hal/sim autochroma_sim)
set(owners_hal/linux autochroma_hal_linux autochroma_hal_linux_camera autochroma_hal_linux_robot)
set(owners_proto/link autochroma_link)
set(owners_firmware/vision ${module_vision})
set(owners_firmware/learning ${module_learning})
set(owners_firmware/planning ${module_planning})
set(owners_firmware/localization ${module_localization})
set(owners_firmware/perception ${module_perception})
set(owners_firmware/telemetry ${module_telemetry})
set(owners_firmware/freespace ${module_freespace})
set(owners_statemachine/hsm ${module_hsm})
set(owners_statemachine/color_learning ${module_color_learning})
set(owners_statemachine/free_space ${module_free_space})
set(owners_groundstation autochroma_gs_core autochroma-gs)
foreach(extra IN ITEMS world robot calibration)
  if(IS_DIRECTORY ${SOURCE_DIR}/firmware/${extra})
    list(APPEND folders firmware/${extra})
    set(owners_firmware/${extra} ${module_${extra}})
  endif()
endforeach()
if(IS_DIRECTORY ${SOURCE_DIR}/proto/wire)
  list(APPEND folders proto/wire)
  set(owners_proto/wire autochroma_wire)
endif()

# Everything `start` links, directly or not.
function(reachable start out)
  set(seen "")
  set(todo ${start})
  while(todo)
    list(POP_FRONT todo t)
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    list(APPEND todo ${deps_${t}})
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

foreach(folder IN LISTS folders)
  set(reach "")
  foreach(owner IN LISTS owners_${folder})
    reachable(${owner} r)
    list(APPEND reach ${r})
  endforeach()
  file(GLOB_RECURSE sources ${SOURCE_DIR}/${folder}/*.cpp ${SOURCE_DIR}/${folder}/*.hpp)
  foreach(src IN LISTS sources)
    file(STRINGS ${src} includes REGEX "^#include \"[a-z_]+/")
    foreach(inc IN LISTS includes)
      string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" module "${inc}")
      if(NOT DEFINED module_${module})
        continue()
      endif()
      set(found FALSE)
      foreach(t IN LISTS module_${module})
        if(t IN_LIST reach)
          set(found TRUE)
        endif()
      endforeach()
      if(NOT found)
        file(RELATIVE_PATH rel ${SOURCE_DIR} ${src})
        list(APPEND problems "${rel}: ${inc} but ${owners_${folder}} links no ${module} target")
      endif()
    endforeach()
  endforeach()
endforeach()

# --- Check 3: the firmware side of the app layer (firmware/app, not its sim/)
# includes nothing of the simulator's: the run loop takes a RobotHal.
file(GLOB firmware_app ${SOURCE_DIR}/firmware/app/*.cpp ${SOURCE_DIR}/firmware/app/*.hpp)
foreach(src IN LISTS firmware_app)
  file(STRINGS ${src} includes REGEX "^#include \"(sim|app/sim)/")
  foreach(inc IN LISTS includes)
    file(RELATIVE_PATH rel ${SOURCE_DIR} ${src})
    list(APPEND problems "${rel}: ${inc}: the firmware side includes the simulator's")
  endforeach()
endforeach()

list(REMOVE_DUPLICATES problems)
list(LENGTH problems count)
if(count GREATER 0)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "${count} layering problem(s):\n  ${text}")
endif()
list(LENGTH edges edge_count)
list(LENGTH targets target_count)
message(STATUS "layering: ${target_count} targets, ${edge_count} edges, all pointing down")
