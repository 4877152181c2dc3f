# counting_new.cpp replaces the global allocation functions, to check that a
# filter cycle allocates nothing; it only counts, so the other tests are unaffected.
autochroma_test(localization_tests
  SOURCES particle_filter_test.cpp ../support/counting_new.cpp
  LIBS autochroma_localization)
