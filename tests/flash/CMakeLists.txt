# autochroma-flash end to end (docs/flash.md): an sshd started by the test on
# 127.0.0.1, a root made for the test, and a fake systemctl that runs the
# package's unit there (Type=notify, as systemd does). The package is the
# build's own, from the `packages_built` fixture (tests/packaging).
add_library(flash_fake_systemd STATIC fake_unit.cpp service_supervisor.cpp)
target_include_directories(flash_fake_systemd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flash_fake_systemd PRIVATE autochroma_options)

autochroma_test(fake_systemd_tests SOURCES fake_unit_test.cpp LIBS flash_fake_systemd)

# The end-to-end flash is integration only, not built for the sanitizer run.
if(AUTOCHROMA_BUILD_INTEGRATION_TESTS)
  add_executable(fake_systemctl fake_systemctl.cpp)
  target_link_libraries(fake_systemctl PRIVATE flash_fake_systemd autochroma_options)

  # A firmware that is READY but sends no telemetry: a broken version.
  add_executable(flash_silent_firmware silent_firmware.cpp)
  target_link_libraries(flash_silent_firmware PRIVATE autochroma_options)

  add_executable(flash_tests flash_test.cpp test_sshd.cpp test_target.cpp test_debs.cpp)
  autochroma_use_test_pch(flash_tests)
  target_include_directories(flash_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(flash_tests PRIVATE GTest::gtest GTest::gtest_main autochroma_options)
  target_compile_definitions(flash_tests PRIVATE
    AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUTOCHROMA_TEST_PACKAGES="${PROJECT_BINARY_DIR}/test-packages"
    AUTOCHROMA_DEB_VERSION="${AUTOCHROMA_DEB_VERSION}"
    AUTOCHROMA_GS_BINARY="$<TARGET_FILE:autochroma-gs>"
    FAKE_SYSTEMCTL="$<TARGET_FILE:fake_systemctl>"
    SILENT_FIRMWARE="$<TARGET_FILE:flash_silent_firmware>")
  add_dependencies(flash_tests autochroma-gs fake_systemctl flash_silent_firmware)
  gtest_discover_tests(flash_tests PROPERTIES LABELS integration FIXTURES_REQUIRED debs TIMEOUT 120
                       DISCOVERY_TIMEOUT 120)
endif()
