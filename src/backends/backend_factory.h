// The one place a head backend is made, for every `smart` subcommand and `smart eval`: the
// simulated head (MuJoCo, EGL) or the firmware over a serial port with real or rendered cameras,
// with the kinematics the controller needs and, where a simulator is behind the images, its
// ground truth and world. In: BackendOptions. Out: a Backend.
#pragma once

#include <memory>
#include <string>

#include "camera/camera_model.h"
#include "head/ground_truth.h"
#include "head/head_backend.h"
#include "head/head_defaults.h"
#include "head/head_kinematics.h"

namespace smart {

class MujocoHead;

struct BackendOptions {
  std::string backend = "sim";  // sim | serial
  std::string scene;  // MJCF scene: the world for sim, the cameras' world for --cameras sim
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  double baseline = kDefaultBaselineM;  // m
  bool realtime = false;                // sim: wait() also waits on the wall clock
  std::string port;                     // serial
  int baud = kDefaultBaud;
  // serial: a link that stops answering is tried again for this long, then the run ends
  double link_give_up_s = 10;
  std::string cameras = "sim";  // serial: "sim" (render scene at the encoder angles), "LEFT,RIGHT"
  CameraModelParams camera;     // the simulated eyes' camera model (sim, --cameras sim)
  // A calibration file (smart calibrate): images undistorted, intrinsics, baseline and encoder
  // zero offsets from it. Empty: the cameras are taken as the model's ideal pinholes.
  std::string calibration;
};

// The head an evaluation runs a scene on: the simulator, or (serial_port non-empty) the firmware
// over that port (the bench's pseudo-terminal or the real head) with the scene rendered at the
// angles and clock it reports; either way with the simulator's ground truth.
BackendOptions evalBackendOptions(const std::string& scene, int width, int height, double baseline,
                                  const CameraModelParams& camera, const std::string& calibration,
                                  const std::string& serial_port, int baud);

struct Backend {
  std::unique_ptr<HeadBackend> head;
  HeadKinematics kinematics;
  // The simulator's ground truth at the frame's angles; null without a simulator (real cameras).
  std::unique_ptr<GroundTruth> truth;
  // The simulated scene behind the images, for pictures (the free camera view) and for moving
  // a calibration board in it (smart calibrate --head); null on real cameras. Owned by head.
  MujocoHead* world = nullptr;
};

// Throws SmartError for an unknown backend, a missing or head-less scene, a port that does not
// open, a firmware that does not answer, cameras that do not open, or a calibration file that is
// malformed or for another image size.
Backend makeBackend(const BackendOptions& options);

// `smart run --seed S`'s start pose: each joint a few degrees off zero (neck tilt half as far), so
// runs with different seeds differ and one seed repeats. Seed 0 is not special here (the
// command line takes 0 for "all joints at zero").
JointVector seededStartPose(uint64_t seed);

}  // namespace smart
