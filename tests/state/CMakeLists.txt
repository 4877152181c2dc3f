# The state directory: its formats, opening (what is trusted, what is set
# aside) and saving. The kill test is in tests/integration/.
autochroma_test(state_tests
  SOURCES state_files_test.cpp state_directory_test.cpp state_damage_test.cpp
  LIBS autochroma_state autochroma_learning)
