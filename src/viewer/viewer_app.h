// `smart view`'s loop: the closed loop run live in a window (ViewerWindow showing HeadView),
// paused, single-stepped and reset from the keys, with the attended region marked preferred or
// refused by a person (training the memory on the spot, saved on exit) and, with speech, the
// head asking about each fixated object.
#pragma once

#include <filesystem>
#include <string>

#include "attention/preference_memory.h"
#include "controllers/vergence_controller.h"
#include "head/head_backend.h"
#include "head/head_kinematics.h"
#include "saliency/saliency_params.h"

namespace smart {

class MujocoHead;

struct ViewerOptions {
  VergenceParams vergence;
  SaliencyParams saliency;
  // Preference memory: loaded when the file exists, else new (with memory_art); trained by the
  // keys and the answers; written (atomically) on exit when anything was trained. Empty: no
  // training. memory_gain: how it modulates the saliency map.
  FuzzyArtParams memory_art = kPreferenceArtDefaults;
  PreferenceGainParams memory_gain;
  std::filesystem::path memory;
  bool speak = false;                          // ask about each fixation (espeak-ng), answers typed
  std::string script;                          // viewer_script.h; the loop starts paused when given
  std::filesystem::path screenshot_dir = ".";  // where the S key saves
  double display_fps = 20;  // window refreshes per second at most while the loop runs
};

// A display is there to open a window on: DISPLAY or WAYLAND_DISPLAY set. Throws SmartError
// pointing to `smart run --record` otherwise.
void requireDisplay();

// Runs until the window is closed, q or Esc, a script's quit, or SIGINT. world (may be null: real
// cameras) is the simulated scene behind the images, for the scene panel's free camera; the
// reset key places the head at rest (HeadBackend::placeAt). Throws SmartError for a bad script
// or memory file before the window opens.
RunSummary runViewer(HeadBackend& head, const HeadKinematics& kinematics, const MujocoHead* world,
                     const ViewerOptions& options);

}  // namespace smart
