smart_add_test(fuzzy_art_test unit fuzzy_art_test.cc LIBS smart_attention)
smart_add_test(hierarchical_art_test unit hierarchical_art_test.cc LIBS smart_attention)
smart_add_test(preference_memory_test unit preference_memory_test.cc LIBS smart_attention)
smart_add_test(memory_file_test unit memory_file_test.cc LIBS smart_attention)
if(TARGET smart_saliency)
  smart_add_test(preference_scene_test render preference_scene_test.cc
                 LIBS smart_attention smart_test_support)
endif()
