autochroma_test(hal_tests SOURCES frontends_test.cpp LIBS autochroma_hal)
