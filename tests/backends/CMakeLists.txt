# The backend factory (src/backends): the simulated head renders, hence label render.
smart_add_test(backend_factory_test render backend_factory_test.cc calibrated_head_test.cc
               LIBS smart_backends smart_sim smart_calibration smart_test_support)
