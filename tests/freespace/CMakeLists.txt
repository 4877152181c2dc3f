autochroma_test(freespace_tests
  SOURCES bird_eye_test.cpp occupancy_grid_test.cpp model_file_test.cpp trainer_test.cpp
          model_selection_test.cpp
          colour_constancy_test.cpp
          scan_match_test.cpp scan_match_map_test.cpp laser_labeler_test.cpp
  LIBS autochroma_freespace autochroma_freespace_trainer)
autochroma_test(fused_map_tests SOURCES fused_map_test.cpp LIBS autochroma_freespace)
