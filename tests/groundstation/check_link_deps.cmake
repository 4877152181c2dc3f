# cmake -DDEPS_FILE=F -DROOT=T -DALLOWED="a;b" -DREQUIRED="c;d" -P check_link_deps.cmake
# Fails when DEPS_FILE (from autochroma_write_link_closure) names an
# autochroma target outside ALLOWED, saying through which target it is
# reached, or lacks one of REQUIRED (the walk itself would be broken).
cmake_minimum_required(VERSION 3.25)
file(STRINGS ${DEPS_FILE} lines)
set(reached "")
set(forbidden "")
foreach(line IN LISTS lines)
  string(REPLACE "\t" ";" fields "${line}")
  list(GET fields 0 target)
  list(GET fields 1 via)
  list(APPEND reached ${target})
  if(target MATCHES "^autochroma" AND NOT target IN_LIST ALLOWED)
    string(APPEND forbidden "\n  ${target} (linked by ${via})")
  endif()
endforeach()
foreach(target IN LISTS REQUIRED)
  if(NOT target IN_LIST reached)
    message(FATAL_ERROR "${ROOT}: ${target} not among its link dependencies in ${DEPS_FILE}: "
                        "the dependency walk is broken")
  endif()
endforeach()
if(forbidden)
  message(FATAL_ERROR "${ROOT} may link only proto/, hal/linux and vision targets "
                      "(docs/architecture.md), but reaches:${forbidden}")
endif()
list(LENGTH reached count)
message(STATUS "${ROOT}: ${count} link dependencies, all allowed")
