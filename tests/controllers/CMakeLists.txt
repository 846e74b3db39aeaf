# One executable per kind of test (fewer links): the units without images, the units on a rendered
# card, and the loop end to end.
smart_add_test(vergence_regression_test vergence vergence_regression_test.cc LIBS smart_eval smart_test_support)
smart_add_test(vergence_step_test vergence vergence_step_test.cc fixation_log_test.cc
               LIBS smart_controllers smart_sim smart_test_support)
smart_add_test(convergence_test unit convergence_test.cc head_ior_test.cc neck_policy_test.cc
               vergence_command_test.cc target_filter_test.cc LIBS smart_controllers)
smart_add_test(silhouette_test vergence silhouette_test.cc LIBS smart_controllers smart_test_support)
smart_add_test(controller_images_test render fixation_acceptance_test.cc object_aim_test.cc
               motion_map_test.cc
               LIBS smart_controllers smart_sim smart_test_support)
