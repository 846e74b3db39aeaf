smart_add_test(head_unit_test unit head_joints_test.cc LIBS smart_head)
