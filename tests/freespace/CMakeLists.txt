autochroma_test(freespace_tests SOURCES bird_eye_test.cpp occupancy_grid_test.cpp
                LIBS autochroma_freespace)
