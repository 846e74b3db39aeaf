// The one place where a head backend is made from the command line: `--backend sim` (MuJoCo,
// EGL) or `--backend serial` (the Atmega128 firmware over a serial port), with the kinematics
// the controller needs and, where a simulator is behind the cameras, the ground truth.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <string>

#include "eval/run_log.h"
#include "head/head_backend.h"
#include "head/head_kinematics.h"

namespace smart {

class SimHead;

struct BackendOptions {
  std::string backend = "sim";  // sim | serial
  std::string scene;  // MJCF scene: the world for sim, the cameras' world for --cameras sim
  int width = 320, height = 240;
  double baseline = 0.12;
  bool realtime = false;
  std::string port;  // serial
  int baud = 57600;
  std::string cameras = "sim";  // serial: "sim" or two video devices "LEFT,RIGHT"
};

struct Backend {
  std::unique_ptr<HeadBackend> head;
  HeadKinematics kinematics;
  TruthProvider truth;                 // empty without a simulator
  RightObjectProvider right_object;    // empty without a simulator
  RegionObjectProvider region_object;  // empty without a simulator
  SimHead* sim = nullptr;              // the simulator backend when --backend sim
};

// Adds --backend, --scene, --width, --height, --baseline, --realtime, --port, --baud, --cameras.
void addBackendOptions(CLI::App& cmd, BackendOptions& options);

// Throws SmartError for an unknown backend, a missing or head-less scene, a port that does not
// open, or a firmware that does not answer.
Backend makeBackend(const BackendOptions& options);

}  // namespace smart
