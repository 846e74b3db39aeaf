smart_add_test(saliency_unit_test unit
               saliency_map_builder_test.cc
               LIBS smart_saliency)
