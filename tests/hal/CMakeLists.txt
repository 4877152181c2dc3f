autochroma_test(hal_tests SOURCES frontends_test.cpp cycle_pacer_test.cpp LIBS autochroma_hal)
