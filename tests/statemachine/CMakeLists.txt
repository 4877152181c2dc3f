# State-machine tests: the engine, and the machines built on it.
autochroma_test(hsm_tests
  SOURCES
    hsm_engine_test.cpp




  LIBS autochroma_hsm)

# Replaces global operator new to count allocations, so it is a binary of its own.
