add_library(smart_head
  head_joints.cc
  head_kinematics.cc
  joint_limits.cc
)
target_link_libraries(smart_head PUBLIC smart_core Eigen3::Eigen opencv_core)
