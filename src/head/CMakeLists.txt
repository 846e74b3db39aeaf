add_library(smart_head
  head_joints.cc
  head_kinematics.cc
)
target_link_libraries(smart_head PUBLIC smart_core Eigen3::Eigen opencv_core)
