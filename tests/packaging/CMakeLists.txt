# The Debian packages of this build (issue 26, docs/packaging.md): the
# `packages_built` fixture runs CPack into test-packages/, and the tests
# read, lint and install what it made. Integration: not in the sanitizer run.
set(AUTOCHROMA_TEST_PACKAGES ${PROJECT_BINARY_DIR}/test-packages)
add_test(NAME packages_built
  COMMAND ${CMAKE_COMMAND} -E env --unset=DESTDIR
          ${CMAKE_CPACK_COMMAND} --config ${PROJECT_BINARY_DIR}/CPackConfig.cmake
          -B ${AUTOCHROMA_TEST_PACKAGES})
set_tests_properties(packages_built PROPERTIES FIXTURES_SETUP debs LABELS integration
                     TIMEOUT 300)

add_executable(packaging_tests packaging_test.cpp)
autochroma_use_test_pch(packaging_tests)
target_include_directories(packaging_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(packaging_tests PRIVATE GTest::gtest GTest::gtest_main autochroma_options)
target_compile_definitions(packaging_tests PRIVATE
  AUTOCHROMA_TEST_PACKAGES="${AUTOCHROMA_TEST_PACKAGES}"
  AUTOCHROMA_DEB_VERSION="${AUTOCHROMA_DEB_VERSION}")
gtest_discover_tests(packaging_tests PROPERTIES LABELS integration FIXTURES_REQUIRED debs
                     TIMEOUT 300)
