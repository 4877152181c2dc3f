# Precompiled headers for the test binaries. GoogleMock, GoogleTest, OpenCV's
# core and the standard library are ~150k lines that every test source parsed
# again: one precompiled header, made once per build by
# autochroma_pch_tests and reused by every test target, parses them once.
# CI builds the tree three times (release, ASan, arm64) on two cores, so this
# is where its time goes. REUSE_FROM needs the same language and code options
# as the donor: every test target links autochroma_options as the donor does,
# and the optimisation level and sanitizers are the build's own. Extra macros
# and warnings may differ. AUTOCHROMA_PCH=OFF builds without it, to check
# that every source includes what it uses.
option(AUTOCHROMA_PCH "Precompile the third-party headers of the test binaries" ON)

if(AUTOCHROMA_PCH AND AUTOCHROMA_BUILD_TESTS)
  add_library(autochroma_pch_tests OBJECT ${PROJECT_SOURCE_DIR}/tests/pch/pch_tests.cpp)
  target_link_libraries(autochroma_pch_tests PRIVATE GTest::gmock GTest::gtest OpenCV::core
                        autochroma_options)
  target_precompile_headers(autochroma_pch_tests PRIVATE
    <gmock/gmock.h> <gtest/gtest.h> <opencv2/core.hpp>
    <algorithm> <array> <chrono> <cmath> <cstdint> <cstring> <filesystem> <fstream>
    <functional> <map> <memory> <optional> <set> <sstream> <string> <string_view>
    <thread> <unordered_map> <utility> <vector>)
endif()

# Test target `name` reuses the tests' precompiled header. The headers'
# directories come too, for a compiler that finds the header stale and reads
# its text instead. GCC 12 reports its -Warray-bounds and
# -Wstringop-overread false positives of libstdc++'s inlined string code (as
# PR 105329 for -Wrestrict) when the header comes precompiled, where it keeps
# them quiet in a system header read as text; the test sources go without
# those two warnings, and ASan checks their bounds at run time.
function(autochroma_use_test_pch name)
  if(TARGET autochroma_pch_tests)
    target_precompile_headers(${name} REUSE_FROM autochroma_pch_tests)
    target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>
                           $<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overread>)
    foreach(lib GTest::gmock OpenCV::core)
      target_include_directories(${name} SYSTEM PRIVATE
                                 $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
    endforeach()
  endif()
endfunction()
