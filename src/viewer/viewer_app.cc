#include "viewer/viewer_app.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <optional>

#include "attention/memory_file.h"
#include "attention/preference_modulator.h"
#include "attention/scan_path_training.h"
#include "controllers/observer_list.h"
#include "core/error.h"
#include "core/image_io.h"
#include "saliency/saliency_map_builder.h"
#include "sim/egl_context.h"
#include "viewer/head_view.h"
#include "viewer/scene_camera.h"
#include "viewer/spoken_prompt.h"
#include "viewer/viewer_script.h"
#include "viewer/viewer_window.h"

namespace smart {
namespace {

using Clock = std::chrono::steady_clock;
double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

volatile std::sig_atomic_t g_interrupted = 0;
void onInterrupt(int) { g_interrupted = 1; }

const char* kKeys =
    "keys: space pause/run  n step  r reset  o overlays  s screenshot  p prefer  x refuse  "
    "c camera  q quit;  mouse on the scene: drag orbit, right-drag pan, wheel zoom";
const char* kKeysWithoutScene =
    "keys: space pause/run  n step  r reset  o overlays  s screenshot  p prefer  x refuse  q quit";

// A fixation the head asked about and whose answer has not been typed yet.
struct Question {
  int fixation = 0;
  Eye eye = Eye::Left;
  cv::Point2d at;
  cv::Mat image;
};

// Records the fixations of a step, for the spoken question.
class FixationCatcher : public VergenceObserver {
 public:
  void onFixation(const FixationEvent& f) override { caught.push_back(f); }
  std::vector<FixationEvent> caught;
};

class Viewer {
 public:
  Viewer(HeadBackend& head, const HeadKinematics& kinematics, const MujocoHead* world,
         const ViewerOptions& o)
      : head_(head), world_(world), options_(o), view_(world != nullptr), builder_(o.saliency) {
    const std::vector<ScriptItem> items = parseViewerScript(o.script);
    script_.assign(items.begin(), items.end());
    paused_ = !o.script.empty();
    require(o.display_fps > 0 && o.display_fps <= 240,
            "--fps must be in (0, 240], got " + std::to_string(o.display_fps));
    draw_interval_ = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / o.display_fps));
    if (!o.memory.empty()) {
      memory_.emplace(
          loadOrCreatePreferenceMemory(o.memory, saliencyFeatureLayout(), o.memory_art));
      memory_->setGainParams(o.memory_gain);
      modulator_.emplace(*memory_);
    }
    controller_.emplace(head, kinematics, o.vergence, o.saliency,
                        modulator_ ? &*modulator_ : nullptr);
    observers_.add(&view_);
    observers_.add(&catcher_);
    if (o.speak && !speech_.available())
      std::fprintf(stderr,
                   "smart view: --speak: espeak-ng is not installed (apt-get install espeak-ng); "
                   "the questions are only printed\n");
  }

  RunSummary run() {
    try {
      return loop();
    } catch (...) {
      saveMemory();  // what was trained before the failure is kept
      throw;
    }
  }

 private:
  RunSummary loop() {
    const Clock::time_point started = Clock::now();
    // The first frame fixes the picture's layout, and the window opens at its size.
    step();
    sharedEglContext().release();  // the window's GLX context is made current next (libglvnd)
    window_.emplace("SMART head", view_.layout().size);
    window_->setSceneRect(view_.layout().scene);
    const auto previous = std::signal(SIGINT, onInterrupt);
    std::printf("%s\n", kKeys);
    std::fflush(stdout);
    bool dirty = true;
    while (!quit_ && !g_interrupted) {
      const bool idle = paused_ && script_.empty() && steps_pending_ == 0 && !dirty;
      window_->poll(idle ? 0.05 : 0);
      if (window_->closeRequested()) break;
      for (ViewerAction a : window_->takeActions()) dirty |= perform(a, {});
      if (steps_pending_ == 0 && !script_.empty() && !pending_screenshot_) {
        const ScriptItem item = script_.front();
        script_.pop_front();
        if (item.action == ViewerAction::Step)
          steps_pending_ += item.repeat;
        else if (item.action == ViewerAction::Answer)
          dirty |= answer(item.answer);
        else
          dirty |= perform(item.action, item.screenshot);
      }
      const CameraMotion m = window_->takeCameraMotion();
      if (m.any() && scene_camera_) {
        scene_camera_->orbit(m.orbit_dx, m.orbit_dy);
        scene_camera_->pan(m.pan_dx, m.pan_dy);
        if (m.zoom != 0) scene_camera_->zoom(m.zoom);
        dirty = true;
      }
      if (!paused_ || steps_pending_ > 0) {
        step();
        if (steps_pending_ > 0) --steps_pending_;
        dirty = true;
      }
      // The terminal is read only when questions are asked (a viewer started in the background
      // of a shell must not touch it).
      if (options_.speak) dirty |= answerQuestions();
      speech_.poll();
      // While running, the window is refreshed at most display_fps times a second: a picture
      // costs more than a control frame here, so drawing every frame would slow the loop down
      // (every frame is in `smart run --record`). Paused: at every change.
      const bool due = paused_ || Clock::now() - last_draw_ >= draw_interval_;
      if ((dirty && due) || pending_screenshot_) {
        draw();
        dirty = false;
      }
    }
    std::signal(SIGINT, previous);
    window_.reset();
    sharedEglContext();  // current again for the renderers' clean-up
    saveMemory();
    const RunSummary summary = controller_->summary();
    const double n = std::max(1, draws_);
    const double wall_s = std::max(1e-9, msBetween(started, Clock::now()) / 1000);
    std::printf(
        "viewer: %d control frames and %d pictures in %.1f s (%.1f frames, %.1f pictures "
        "per second); mean ms per picture: scene view %.1f | composition %.1f | window "
        "%.1f; control frame %.1f ms (median)\n",
        summary.frames, draws_, wall_s, summary.frames / wall_s, draws_ / wall_s, draw_ms_[0] / n,
        draw_ms_[1] / n, draw_ms_[2] / n, summary.median.total_ms);
    return summary;
  }

  void step() {
    sharedEglContext();  // current for the eyes' and the scene's rendering
    catcher_.caught.clear();
    controller_->step(&observers_);
    for (const FixationEvent& f : catcher_.caught) {
      std::printf("fixation #%d: %s master, depth %.3f m after %d frames\n", f.index,
                  std::string(kEyeNames[static_cast<int>(f.master)]).c_str(), f.depth_m, f.frames);
      if (options_.speak) ask(f);
    }
    std::fflush(stdout);
  }

  // Does what a key or script item asks; true when the picture changes.
  bool perform(ViewerAction a, const std::filesystem::path& screenshot) {
    switch (a) {
      case ViewerAction::TogglePause:
        paused_ = !paused_;
        steps_pending_ = 0;
        return true;
      case ViewerAction::Step:
        paused_ = true;
        ++steps_pending_;
        return true;
      case ViewerAction::Reset:
        reset();
        return true;
      case ViewerAction::ToggleOverlays:
        overlays_.scan_path = overlays_.landmark = overlays_.labels = !overlays_.landmark;
        return true;
      case ViewerAction::Screenshot:
        pending_screenshot_ = screenshot.empty() ? nextScreenshotName() : screenshot;
        return true;
      case ViewerAction::Prefer:
        trainAttended(Supervision::Prefer);
        return true;
      case ViewerAction::Refuse:
        trainAttended(Supervision::Refuse);
        return true;
      case ViewerAction::ResetCamera:
        if (scene_camera_) scene_camera_->resetView();
        return true;
      case ViewerAction::Quit:
        quit_ = true;
        return false;
      case ViewerAction::Answer:  // a scripted answer: handled where the script is read
        return false;
    }
    return false;
  }

  void reset() {
    // Back to the rest pose (the simulator at once, a real head when it has come to rest there),
    // searching with a fresh IOR.
    head_.placeAt(JointVector::Zero());
    controller_->reset();
    view_.reset();
    message_ = "reset: rest pose, IOR forgotten";
  }

  std::filesystem::path nextScreenshotName() {
    for (;; ++screenshot_count_) {
      const std::filesystem::path p =
          options_.screenshot_dir / ("smart-view-" + std::to_string(screenshot_count_) + ".png");
      if (!std::filesystem::exists(p)) return p;
    }
  }

  void train(Supervision s, Eye eye, cv::Point2d at, const cv::Mat& image,
             const std::string& what) {
    if (!memory_) {
      message_ = "no --memory FILE: nothing to train";
      return;
    }
    builder_.compute(image, maps_);
    const Resonance r = trainRegionAt(maps_, options_.saliency.scan_path, at, s, *memory_);
    ++trained_[s == Supervision::Prefer ? 0 : 1];
    char text[200];
    std::snprintf(text, sizeof text, "%s %s: the %s eye's region at (%.0f, %.0f), category %d",
                  s == Supervision::Prefer ? "preferred" : "refused", what.c_str(),
                  std::string(kEyeNames[static_cast<int>(eye)]).c_str(), at.x, at.y, r.category);
    message_ = text;
    std::printf("%s\n", text);
    std::fflush(stdout);
  }

  void trainAttended(Supervision s) {
    const std::optional<AttendedPlace> place = view_.attended();
    if (!place) {
      message_ = "nothing attended yet";
      return;
    }
    train(s, place->eye, place->at, view_.eyeImage(place->eye), "the attended region");
  }

  void ask(const FixationEvent& f) {
    const int e = static_cast<int>(f.master);
    question_ = Question{f.index, f.master, f.position[e], view_.eyeImage(f.master).clone()};
    std::printf(
        "head: fixation #%d, %.2f m away: do you prefer it? [y]es / [n]o, refuse it / "
        "Enter: skip\n",
        f.index, f.depth_m);
    char spoken[120];
    std::snprintf(spoken, sizeof spoken,
                  "I am looking at something %.1f metres away. Do you prefer it?", f.depth_m);
    speech_.say(spoken);
  }

  bool answerQuestions() {
    bool changed = false;
    while (const std::optional<std::string> line = answers_.next()) changed |= answer(*line);
    return changed;
  }

  // y / yes: prefer, n / no: refuse, Enter / s / skip: neither. Without a question pending (typed
  // ahead, or no --speak) the line is ignored.
  bool answer(const std::string& a) {
    if (!question_) return false;
    const std::string what = "fixation #" + std::to_string(question_->fixation);
    if (a == "y" || a == "yes")
      train(Supervision::Prefer, question_->eye, question_->at, question_->image, what);
    else if (a == "n" || a == "no")
      train(Supervision::Refuse, question_->eye, question_->at, question_->image, what);
    else if (!a.empty() && a != "s" && a != "skip") {
      std::printf("please answer y, n or Enter (skip)\n");
      std::fflush(stdout);
      return false;
    }
    question_.reset();
    return true;
  }

  void draw() {
    last_draw_ = Clock::now();
    ++draws_;
    if (view_.layout().scene.area() > 0) {
      sharedEglContext();  // current for the scene's rendering (released while the window draws)
      if (!scene_camera_)
        scene_camera_ = std::make_unique<SceneCamera>(*world_, view_.layout().scene.width,
                                                      view_.layout().scene.height);
      scene_camera_->render(view_.gaze(), scene_image_);
    }
    std::string note = paused_ ? "PAUSED  " : "running  ";
    if (memory_)
      note += "memory " + std::to_string(memory_->preferred().categoryCount()) + " preferred, " +
              std::to_string(memory_->refused().categoryCount()) + " refused  ";
    note += message_ + "\n" + (scene_camera_ ? kKeys : kKeysWithoutScene);
    view_.setNote(note);
    const auto t1 = Clock::now();
    view_.compose(overlays_, scene_camera_ ? &scene_image_ : nullptr, picture_);
    // The window's GLX context can be current only when the EGL one is not (libglvnd).
    sharedEglContext().release();
    const auto t2 = Clock::now();
    cv::Mat shot;
    window_->show(picture_, pending_screenshot_ ? &shot : nullptr);
    const auto t3 = Clock::now();
    draw_ms_[0] += msBetween(last_draw_, t1);
    draw_ms_[1] += msBetween(t1, t2);
    draw_ms_[2] += msBetween(t2, t3);
    if (pending_screenshot_) {
      try {
        writePngAtomically(*pending_screenshot_, shot);
        std::printf("screenshot: %s\n", pending_screenshot_->string().c_str());
        std::fflush(stdout);
        message_ = "saved " + pending_screenshot_->string();
      } catch (const SmartError& e) {
        // A screenshot that cannot be written is no reason to end the session.
        std::fprintf(stderr, "smart view: screenshot: %s\n", e.what());
        message_ = std::string("screenshot failed: ") + e.what();
      }
      pending_screenshot_.reset();
    }
  }

  void saveMemory() {
    if (!memory_ || trained_[0] + trained_[1] == 0 || memory_saved_) return;
    memory_saved_ = true;  // once, also when writing fails
    savePreferenceMemory(options_.memory, *memory_);
    std::printf(
        "memory %s: %d preferred and %d refused regions trained now; categories %d "
        "preferred, %d refused\n",
        options_.memory.string().c_str(), trained_[0], trained_[1],
        memory_->preferred().categoryCount(), memory_->refused().categoryCount());
  }

  HeadBackend& head_;
  const MujocoHead* world_;  // the scene panel's world (null: real cameras, no panel)
  ViewerOptions options_;
  std::optional<PreferenceMemory> memory_;
  std::optional<PreferenceModulator> modulator_;
  std::optional<VergenceController> controller_;
  HeadView view_;
  FixationCatcher catcher_;
  ObserverList observers_;
  SaliencyMapBuilder builder_;
  SaliencyMaps maps_;
  std::deque<ScriptItem> script_;
  std::optional<ViewerWindow> window_;
  std::unique_ptr<SceneCamera> scene_camera_;
  HeadViewOverlays overlays_;
  SpeechOutput speech_;
  TerminalAnswers answers_;
  std::optional<Question> question_;
  cv::Mat scene_image_, picture_;
  std::optional<std::filesystem::path> pending_screenshot_;
  std::string message_;
  bool paused_ = false, quit_ = false, memory_saved_ = false;
  int steps_pending_ = 0, screenshot_count_ = 1;
  int draws_ = 0;
  double draw_ms_[3] = {0, 0, 0};  // scene view, composition, window
  Clock::time_point last_draw_;
  Clock::duration draw_interval_{};
  int trained_[2] = {0, 0};
};

}  // namespace

void requireDisplay() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x && *x) || (wayland && *wayland)) return;
  throw SmartError(
      "smart view needs a display (DISPLAY is not set); without one, record the same panels "
      "headless with `smart run --record DIR`, or run the viewer under xvfb-run");
}

RunSummary runViewer(HeadBackend& head, const HeadKinematics& kinematics, const MujocoHead* world,
                     const ViewerOptions& options) {
  Viewer viewer(head, kinematics, world, options);
  return viewer.run();
}

}  // namespace smart
