# Short end-to-end runs of Algorithm 1 in the simulator, on a small world.
autochroma_test(integration_tests SOURCES learning_run_test.cpp LIBS autochroma_run)
