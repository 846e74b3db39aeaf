// MujocoHead: a MuJoCo scene (MJCF file that includes models/smart_head.xml) with the SMART head
// in it: loads and validates the model, steps physics, commands the joints, reads the sensors.
// Inputs: joint targets (rad). Outputs: joint angles, tilt accelerometer, camera poses, objects.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/pinhole_camera.h"
#include "head/head_joints.h"
#include "head/head_kinematics.h"
#include "head/joint_limits.h"
#include "sim/scene_motion.h"

struct mjModel_;
struct mjData_;

namespace smart {

// A named body of the scene that is not the head: a thing to look at.
// Its class is the part of its name before the first '_' ("mug_2" is a "mug"), or the data of a
// custom text field "class:NAME" when the scene gives one.
struct SceneObject {
  int id = 0;  // MuJoCo body id; the value of its pixels in segmentation images
  std::string name;
  std::string object_class;
};

class MujocoHead {
 public:
  // Loads scene_file; throws SmartError for a missing or malformed file or a scene without the
  // head (naming the missing joint, actuator, camera or sensor).
  explicit MujocoHead(const std::filesystem::path& scene_file);
  ~MujocoHead();
  MujocoHead(const MujocoHead&) = delete;
  MujocoHead& operator=(const MujocoHead&) = delete;

  const mjModel_* model() const { return model_.get(); }
  mjData_* data() { return data_.get(); }
  const mjData_* data() const { return data_.get(); }
  const std::filesystem::path& sceneFile() const { return scene_file_; }

  // Physics: `steps` steps of mj_step (`before_step(k)` first, when given, e.g. to set the
  // controls), then the poses of bodies and cameras and the sensors are recomputed at the new
  // state. mj_step leaves them where they were before its last integration, so without that a
  // render or the ground truth would show the joints one step (2 ms) behind jointAngles().
  void step(int steps = 1, const std::function<void(int)>& before_step = {});
  double time() const;
  double timestep() const;
  // Back to the model's initial state (time 0, joints at 0, targets 0).
  void reset();
  // Sets the simulation's clock to t (s) and the scene's moving bodies to where they are then,
  // without stepping physics: a scene rendered at a hardware head's clock (SimStereoSource).
  void setSceneTime(double t);

  // Joints, radians, HeadJoint order.
  JointVector jointAngles() const;
  JointVector jointVelocities() const;
  JointVector jointTargets() const;
  // Position-actuator targets; throws SmartError naming the joint when a target is outside its
  // range (a command beyond a limit is never sent).
  void setJointTargets(const JointVector& targets);
  // Places the joints at q with zero velocity and targets q, then recomputes kinematics.
  void setPose(const JointVector& q);
  const JointLimits& limits() const { return limits_; }
  const JointVector& lowerLimits() const { return limits_.lower; }
  const JointVector& upperLimits() const { return limits_.upper; }
  const JointVector& velocityLimits() const { return limits_.velocity; }
  double encoderCountsPerRevolution() const { return encoder_counts_per_rev_; }

  // Accelerometer on the head plate (m/s^2, sensor frame): gravity when the head is still.
  Eigen::Vector3d tiltAcceleration() const;

  // Cameras. Pose maps camera-frame points (OpenCV convention: +x right, +y down, +z forward)
  // to world points. Intrinsics for an image of width x height from the camera's fovy.
  int cameraId(Eye eye) const { return camera_ids_[static_cast<int>(eye)]; }
  Eigen::Isometry3d cameraPose(Eye eye) const;
  PinholeCamera cameraIntrinsics(Eye eye, int width, int height) const;
  // Mounting errors of a real head (camera model): the camera turned on its eye's shaft by
  // zero_offset (rad, about the pan axis: the true pan is the encoder's angle + zero_offset) and
  // pitched by pitch_offset (rad, positive looks down) from the model's mounting. Kinematics are
  // recomputed; (0, 0) restores the model's camera.
  void setCameraMounting(Eye eye, double zero_offset_rad, double pitch_offset_rad);
  // The vertical field of view renders use (rad): the camera model renders a wider pinhole.
  void setCameraFovy(Eye eye, double fovy_rad);
  // Multisampling of offscreen renders made after this (<visual><quality offsamples>): a camera
  // integrates light over each pixel, edges are never aliased as a single sample makes them.
  void setOffscreenSamples(int samples);

  // Distance between the optical centres at zero eye pan, and a new one (moves the eye bodies
  // symmetrically about the head's mid-plane; kinematics recomputed).
  double baseline() const;
  void setBaseline(double metres);

  // The kinematic chain's offsets as this model has them (after setBaseline), and the pose of
  // the head base (the pedestal) in the world.
  HeadGeometry geometry() const;
  Eigen::Isometry3d worldTbase() const;

  const std::vector<SceneObject>& objects() const { return objects_; }
  // The scene's scripted motion ("trajectory:BODY" texts), applied before every physics step and
  // at every recomputed state, so a render shows each mover where it is at time().
  const SceneMotion& motion() const { return motion_; }
  // The world position of an object's body frame (a mover's is where its trajectory is now).
  Eigen::Vector3d bodyPosition(int body_id) const;
  // The object a body belongs to (its top-level body), or nullptr for the world and the head.
  const SceneObject* objectOfBody(int body_id) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel_* m) const;
  };
  struct DataDeleter {
    void operator()(mjData_* d) const;
  };

  void validateHead();
  void collectObjects();

  std::filesystem::path scene_file_;
  std::unique_ptr<mjModel_, ModelDeleter> model_;
  std::unique_ptr<mjData_, DataDeleter> data_;
  std::array<int, kHeadJointCount> qpos_adr_{}, dof_adr_{}, actuator_ids_{};
  std::array<int, 2> camera_ids_{}, eye_body_ids_{};
  std::array<Eigen::Quaterniond, 2> model_camera_quat_;  // cam_quat as the model has it
  int head_body_id_ = -1;
  int tilt_body_id_ = -1;
  int tilt_sensor_adr_ = -1;
  JointLimits limits_;
  double encoder_counts_per_rev_ = 0;
  std::vector<SceneObject> objects_;
  std::vector<int> object_index_of_body_;  // -1 where the body is no object
  SceneMotion motion_;
};

}  // namespace smart
