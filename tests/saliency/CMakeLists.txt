smart_add_test(saliency_unit_test unit
               saliency_map_builder_test.cc
               scan_path_test.cc
               center_surround_test.cc
               symmetry_map_test.cc
               ica_test.cc
               LIBS smart_saliency)
# Runs the smart binary (CLI behaviour end to end).
smart_add_test(saliency_command_test unit saliency_command_test.cc
               LIBS smart_saliency smart_test_support)
