#include "controllers/vergence_controller.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include "controllers/convergence.h"
#include "controllers/fixation_acceptance.h"
#include "controllers/fixation_watch.h"
#include "controllers/head_ior.h"
#include "controllers/landmark_search.h"
#include "controllers/neck_policy.h"
#include "controllers/object_aim.h"
#include "controllers/target_filter.h"
#include "controllers/vergence_command.h"
#include "core/running_median.h"
#include "stereo/triangulation.h"

namespace smart {
namespace {

using Clock = std::chrono::steady_clock;
// The firmware's link watchdog (hw/firmware/control.h, SMART_FW_LINK_TIMEOUT_MS): motors off.
constexpr double kMotorsIdleAfterS = 0.25;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

struct VergenceController::Impl {
  enum class Phase { Search, Verge, Hold, Pursue };

  HeadBackend& head;
  HeadKinematics kinematics;
  VergenceParams params;
  JointLimits limits;
  LandmarkSearch search;
  HeadIor ior;
  NeckPolicy neck;
  LandmarkTracker tracker;
  ObjectAim aim_finder;
  ConvergenceMonitor convergence;
  FixationAcceptance acceptance;

  StereoFrame frame;
  std::array<cv::Mat, 2> color;  // headers over frame's images
  Phase phase = Phase::Search;
  bool started = false;  // false until the first frame (and after a reset): the neck is taken as is

  // The landmark being verged on.
  AimedLandmark aim;
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();      // the tracked point, head-base frame
  Eigen::Vector3d chosen_point = Eigen::Vector3d::Zero();  // the landmark when it was chosen
  double start_time = 0;
  int frames = 0;   // control frames since it was chosen
  int coasted = 0;  // frames in a row the landmark was lost in a fast turn's smeared images
  double saliency = 0, stereo_saliency = 0;
  double depth_estimate = NAN;
  // The depth the tracker's template was cut at, and its cut count then: a pursued target's
  // template is matched at the size it has now (LandmarkTracker::setTemplateScale).
  double template_depth_m = NAN;
  int template_cuts = 0;

  // The landmark's state (position, velocity): a moving one is acquired and pursued.
  TargetFilter filter;
  // The last still fixation's object, watched while the search goes on: pursued if it moves.
  FixationWatch watch;
  bool rebase_filter = false;  // the aim moved: the next point is another spot of the target
  int acquire_count = 0;       // frames in a row within acquire_deg of a moving landmark
  // A still fixation held (PursuitParams::hold_frames): frames left, and what its end masks.
  int hold_left = 0;
  Eigen::Vector3d held_point = Eigen::Vector3d::Zero();
  double held_extent_px = 0;
  int held_index = 0;
  // While pursuing: since when the target was lost or still (NaN: it is not), whether the
  // master's error is a catch-up saccade's, what was measured and aimed at this frame.
  double lost_since = NAN, still_since = NAN;
  bool catching_up = false, target_seen = false;
  bool moved_inside = false;  // the pursuit's track moved inside the object (once per pursuit)
  Eigen::Vector3d target_measured = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_predicted = Eigen::Vector3d::Zero();
  // The frame's read (the angles the commands start from) and its images' exposure time (late
  // images: StereoFrame::frames_late).
  JointVector angles_now = JointVector::Zero(), velocities_now = JointVector::Zero();
  double time_now = 0, image_time = 0;

  int fixation_index = 0;
  double first_frame_time = 0;
  RunSummary summary;
  // Per-stage medians in fixed memory: a run of any length keeps its RSS flat.
  RunningMedian t_grab, t_saliency, t_select, t_track, t_command, t_total;
  // The joint angles read at the last frames, by frame number: late images (StereoFrame::
  // frames_late) are paired with the angles they were exposed at.
  static constexpr int kAngleHistory = 16;
  std::array<JointVector, kAngleHistory> recent_angles, recent_velocities;

  Impl(HeadBackend& h, const HeadKinematics& k, const VergenceParams& p, const SaliencyParams& s,
       RegionModulator* topdown)
      : head(h),
        kinematics(k),
        params(p),
        limits(h.limits()),
        search(s, p.search, p.landmark, topdown),
        ior(k, p.ior),
        neck(p.neck, limits),
        tracker(p.tracker),
        aim_finder(p.aim, p.object_centre),
        convergence(p.convergence, p.control_period_s),
        acceptance(p.acceptance, p.aim, p.object_centre),
        filter(p.pursuit.filter),
        watch(p.pursuit.watch, p.tracker, p.pursuit.filter) {}

  const PinholeCamera& camera() const { return frame.left.camera; }
  double iorRadiusPx() const { return search.iorRadiusPx(camera()); }
  // The IOR disc of a place: at least the scan path's IOR radius, or the fixated object's
  // extent_px when that is larger.
  double iorAngle(double extent_px = 0) const {
    return std::atan(std::max(iorRadiusPx(), 1.2 * extent_px) / camera().fx);
  }
  void maskForAWhile(const Eigen::Vector3d& point, double now) {
    ior.addTemporary(point, iorAngle(), now);
  }
  void send(const JointVector& targets) { head.write(limits.clamp(targets)); }
  void verge(const HeadState& state) {
    send(vergenceTargets(camera(), state.angles, aim.position, aim.master, neck.panTarget()));
  }

  // Pursuit's command: both eyes onto the target's point predicted lead_s after this frame's
  // read (and the images' age), from the angles read now; the neck takes over the gaze when it
  // is farther than neck_share_deg from it, the eyes counter-rotating by the neck's expected turn
  // over the next frame. The eyes' targets are the exact pinhole angles (vergenceTargets).
  void pursuitCommand() {
    const Eigen::Vector3d point = filter.positionAt(time_now + params.pursuit.lead_s);
    target_predicted = point;
    JointVector target = angles_now;
    std::optional<cv::Point2d> px[2];
    for (int e = 0; e < 2; ++e)
      px[e] = projectToEye(kinematics, camera(), static_cast<Eye>(e), angles_now, point);
    // The tilt turns onto where the target will be a tilt's lag ahead.
    const auto tilt_px = projectToEye(kinematics, camera(), aim.master, angles_now,
                                      filter.positionAt(time_now + params.pursuit.tilt_lead_s));
    for (int e = 0; e < 2; ++e)
      if (px[e])
        target[2 + e] = angles_now[2 + e] - camera().horizontalAngle(toContinuousPixel(*px[e]).x());
    if (tilt_px)
      target[1] = angles_now[1] + camera().verticalAngle(toContinuousPixel(*tilt_px).y());
    const double gaze = angles_now[0] + 0.5 * (target[2] + target[3]);
    if (std::abs(gaze - neck.panTarget()) * 180 / M_PI > params.pursuit.neck_share_deg)
      neck.follow(limits.clamp(JointVector(gaze, 0, 0, 0))[0]);
    target[0] = neck.panTarget();
    const double neck_turn = velocities_now[0] * params.control_period_s;
    target[2] -= neck_turn;
    target[3] -= neck_turn;
    send(target);
  }
  // The filter takes the aimed point p of this frame (another spot after the aim moved).
  void measureTarget(const StereoPoint& p, const JointVector& velocities) {
    if (!params.pursuit.enabled || !p.valid) return;
    if (rebase_filter) {
      filter.rebase(p.base_point, image_time);
      rebase_filter = false;
    } else {
      filter.update(p.base_point, image_time);
    }
    if (gazeSpeedRadS(velocities) > params.pursuit.measure_max_gaze_speed_rad_s)
      filter.restartMotionTest();
    target_measured = p.base_point;
  }
  bool targetMoves() const { return params.pursuit.enabled && filter.moving(); }
  void pursuitEvent(VergenceObserver* obs, PursuitEvent::Kind kind, double t,
                    std::string reason = "", double error_deg = 0) {
    if (!obs) return;
    PursuitEvent e;
    e.kind = kind;
    e.t = t;
    e.master = aim.master;
    e.position = aim.position[aim.masterIndex()];
    e.base_point = filter.positionAt(t);
    e.velocity = filter.velocity();
    e.error_deg = error_deg;
    e.reason = std::move(reason);
    obs->onPursuit(e);
  }

  void reject(VergenceObserver* obs, const HeadState& state, Eye eye, const AttendedRegion& region,
              const std::string& reason, double ncc) {
    ++summary.rejections;
    if (obs) obs->onRejection({state.time, eye, region, reason, ncc});
  }

  // The landmark being verged on is given up: masked for a while, and the search goes on.
  void abandon(const HeadState& state, VergenceObserver* obs, const std::string& reason,
               double ncc) {
    AttendedRegion r;
    r.x = aim.position[aim.masterIndex()].x;
    r.y = aim.position[aim.masterIndex()].y;
    reject(obs, state, aim.master, r, reason, ncc);
    ++summary.abandoned;
    maskForAWhile(estimate, state.time);
    phase = Phase::Search;
  }

  // Search: saliency, scan paths and the landmark's choice; verge on it, or turn when stalled.
  void searchFrame(const HeadState& state, VergenceObserver* obs, StageTimes& times) {
    const JointVector& q = state.angles;
    auto t0 = Clock::now();
    ior.expire(state.time);
    search.attend(color, ior, q, camera());
    times.saliency_ms += msSince(t0);
    t0 = Clock::now();
    const LandmarkSelection selection = search.select(color, kinematics, q, camera());
    for (const RejectedCandidate& r : selection.rejected) {
      reject(obs, state, r.master, r.region, r.reason, r.best_ncc);
      maskForAWhile(
          pointAlongSight(kinematics, camera(), r.master, q, {r.region.x, r.region.y}, 1.5),
          state.time);
    }
    if (search.ranOut()) ior.relieve();
    if (selection.landmark) {
      startVerging(*selection.landmark, state, obs);
    } else if (const auto turn = neck.afterEmptySearch(q)) {
      head.write(*turn);
    }
    times.select_ms = msSince(t0);
  }

  void startVerging(const StereoLandmark& l, const HeadState& state, VergenceObserver* obs) {
    std::string reason;
    if (!tracker.start(color, l, &reason)) {
      reject(obs, state, l.master, l.master_region, reason, l.ncc);
      maskForAWhile(l.point.base_point, state.time);
      return;
    }
    if (!acceptance.worthVerging(color, l, iorRadiusPx())) {
      reject(obs, state, l.master, l.master_region, "no bounded object around the candidate",
             l.ncc);
      maskForAWhile(l.point.base_point, state.time);
      return;
    }
    phase = Phase::Verge;
    template_depth_m = l.point.depth_m;
    template_cuts = tracker.templateCuts();
    aim.master = l.master;
    estimate = l.point.base_point;
    chosen_point = l.point.base_point;
    depth_estimate = l.point.depth_m;
    aim.offset = aim_finder.offsetAtChoice(color, l, tracker, iorRadiusPx());
    acceptance.restart();
    convergence.restart();
    aim.follow(tracker);
    saliency = l.saliency;
    stereo_saliency = l.stereo_saliency;
    start_time = state.time;
    frames = 0;
    coasted = 0;
    filter.restart(l.point.base_point, image_time);
    tracker.setAdaptive(false);
    rebase_filter = false;
    acquire_count = 0;
    verge(state);
  }

  // A template cut since the last frame (a re-aim, a move inside) was cut at about this depth.
  void noteTemplateCut() {
    if (tracker.templateCuts() == template_cuts) return;
    template_cuts = tracker.templateCuts();
    template_depth_m = depth_estimate;
  }

  // The tracked point in 3-D, from the tracked features at joints q (unchanged where the lines of
  // sight do not meet): where the landmark is looked for next frame.
  void estimateFromFeatures(const JointVector& q) {
    const StereoPoint tracked =
        triangulateLandmark(kinematics, q, camera(), toContinuousPixel(aim.feature[0]),
                            toContinuousPixel(aim.feature[1]));
    if (tracked.valid) estimate = tracked.base_point;
  }

  // Verge: track the landmark, command the eyes onto the aim; once converged, verify.
  void vergeFrame(const HeadState& state, VergenceObserver* obs, StageTimes& times) {
    const JointVector& q = state.angles;
    auto t0 = Clock::now();
    ++frames;
    std::array<cv::Point2d, 2> predicted;
    for (int e = 0; e < 2; ++e) {
      const auto px = projectToEye(kinematics, camera(), static_cast<Eye>(e), q, estimate);
      predicted[e] = px ? *px : aim.feature[e];
    }
    const bool found = tracker.update(color, predicted);
    const double ncc[2] = {tracker.score(0), tracker.score(1)};
    const double worst_ncc = std::min(ncc[0], ncc[1]);
    times.track_ms += msSince(t0);  // after the watch's, if any
    if (!found) {
      if (gazePanSpeedRadS(state.velocities) > params.tracker.coast_min_gaze_speed_rad_s &&
          coasted < params.tracker.coast_max_frames) {
        ++coasted;  // the last command stands: the eyes finish the turn
        return;
      }
      return abandon(state, obs, "landmark lost while verging", worst_ncc);
    }
    coasted = 0;
    aim.follow(tracker);
    // The tracked landmark's point predicts where to look for it next frame; the aimed point's
    // is the fixation's depth.
    estimateFromFeatures(q);
    const StereoPoint p =
        triangulateLandmark(kinematics, q, camera(), toContinuousPixel(aim.position[0]),
                            toContinuousPixel(aim.position[1]));
    if (p.valid) depth_estimate = p.depth_m;
    noteTemplateCut();
    measureTarget(p, state.velocities);
    const ConvergenceReading r =
        convergence.update(camera(), aim.position, aim.master, state.velocities);
    spdlog::debug(
        "track t={:.3f} frame {} err L {:.3f} R {:.3f} V {:.3f} deg, ncc {:.2f}/{:.2f}, |v| "
        "{:.3f}, depth {:.3f}; target {:.1f} deg/s {:.2f} m/s{}",
        state.time, frames, r.horizontal_deg[0], r.horizontal_deg[1], r.vertical_deg, ncc[0],
        ncc[1], state.velocities.cwiseAbs().maxCoeff(), depth_estimate,
        filter.fittedAngularSpeedDegS(), filter.fittedRadialSpeedMS(),
        filter.moving() ? " moving" : "");
    // The images' smear by the gaze's turn during their exposure (the frame's velocities are
    // those at its exposure).
    const double smear_px = gazeSpeedRadS(state.velocities) * frame.exposure_s * camera().fx;
    if (aim_finder.reaimNearConvergence(color, r, smear_px, iorRadiusPx(), tracker, aim)) {
      // A track re-anchored inside the object follows another point: the next frame looks for
      // it where that point projects, not where the old one did (which may lie beyond the
      // tracker's search window: the landmark would be lost at once).
      estimateFromFeatures(q);
      convergence.restart();
      rebase_filter = true;
      t0 = Clock::now();
      verge(state);
      times.command_ms += msSince(t0);
      return;
    }
    const bool moves = targetMoves();
    if (moves) {
      // A moving landmark: acquired once both eyes stay on it while they follow it (they never
      // settle), verified as a still one is.
      const double within = params.pursuit.acquire_deg;
      const bool on = std::abs(r.horizontal_deg[0]) < within &&
                      std::abs(r.horizontal_deg[1]) < within && std::abs(r.vertical_deg) < within;
      acquire_count = on ? acquire_count + 1 : 0;
      if (acquire_count >= params.pursuit.acquire_frames && p.valid)
        return verifyFrame(state, obs, p, ncc, true);
    } else {
      acquire_count = 0;
      if (r.converged() && p.valid) return verifyFrame(state, obs, p, ncc);
    }
    if (convergence.notApproaching(frames, r))
      return abandon(state, obs,
                     fmt::format("not approaching: {} frames and still {:.2f} deg off", frames,
                                 r.worstHorizontalDeg()),
                     worst_ncc);
    if (convergence.outOfFrames(frames))
      return abandon(state, obs, "not converged within " + std::to_string(frames) + " frames",
                     worst_ncc);
    t0 = Clock::now();
    if (moves) {
      pursuitCommand();
    } else {
      verge(state);
    }
    times.command_ms += msSince(t0);
  }

  // Verify: the acceptance tests on the converged point p; a fixation, a moved aim, or given up.
  // A moving landmark (moving) is not a return to a fixated region wherever it is now.
  void verifyFrame(const HeadState& state, VergenceObserver* obs, const StereoPoint& p,
                   const double (&ncc)[2], bool moving = false) {
    const JointVector& q = state.angles;
    const IorPlace* returned = moving ? nullptr : ior.fixatedRegionAt(aim.master, q, p.base_point);
    const FixationVerdict v = acceptance.judge(color, aim, ncc, returned, iorRadiusPx());
    if (v.kind == FixationVerdict::Kind::MoveAim) {
      aim.offset += v.move;
      convergence.restart();
      aim.follow(tracker);
      rebase_filter = true;
      acquire_count = 0;
      verge(state);
      return;
    }
    if (v.kind == FixationVerdict::Kind::Reject) {
      // A return: the chosen spot joins the region's IOR, so that it is not chosen again.
      if (v.returned) ior.add(chosen_point, iorAngle());
      return abandon(state, obs, v.reason, std::min(ncc[0], ncc[1]));
    }
    fixated(state, obs, p, ncc, v.here, moving);
  }

  // Fixated: the event, the converged region masked for the rest of the run, the neck recentred.
  // A moving target (pursue) is followed from here; its region is masked when the pursuit ends.
  void fixated(const HeadState& state, VergenceObserver* obs, const StereoPoint& p,
               const double (&ncc)[2], const ObjectCentre& here, bool pursue = false) {
    FixationEvent f;
    f.index = fixation_index++;
    f.t = state.time;
    f.master = aim.master;
    f.frames = frames;
    // Both times are sums of physics steps: round away their float residue (10 frames of 20 ms
    // are 200 ms, not 200.0000000003).
    f.convergence_s = std::round((state.time - start_time) * 1e6) * 1e-6;
    f.joints = state.angles;
    f.depth_m = p.depth_m;
    f.fig9_case = p.top_view.fig9_case;
    f.base_point = p.base_point;
    f.ncc[0] = ncc[0];
    f.ncc[1] = ncc[1];
    f.saliency = saliency;
    f.stereo_saliency = stereo_saliency;
    f.position[0] = aim.position[0];
    f.position[1] = aim.position[1];
    ++summary.fixations;
    if (pursue) {
      if (obs) obs->onFixation(f);
      return startPursuit(state, obs);
    }
    const double extent = aim_finder.convergedExtentPx(color, aim, here, tracker, iorRadiusPx());
    spdlog::debug("fixation at base ({:.3f}, {:.3f}, {:.3f}) fitted {:.2f} deg/s {:.3f} m/s",
                  p.base_point.x(), p.base_point.y(), p.base_point.z(),
                  filter.fittedAngularSpeedDegS(), filter.fittedRadialSpeedMS());
    held_point = p.base_point;
    held_extent_px = extent;
    held_index = f.index;
    if (params.pursuit.enabled && params.pursuit.hold_frames > 0) {
      phase = Phase::Hold;
      hold_left = params.pursuit.hold_frames;
      if (obs) obs->onFixation(f);
      return;
    }
    endHold(state);
    if (obs) obs->onFixation(f);
  }

  // A fixated target moves: it is followed from here (its region is not masked).
  void startPursuit(const HeadState& state, VergenceObserver* obs) {
    phase = Phase::Pursue;
    watch.stop();
    tracker.setAdaptive(true);
    ++summary.pursuits;
    lost_since = still_since = NAN;
    catching_up = false;
    moved_inside = false;
    pursuitEvent(obs, PursuitEvent::Kind::Start, state.time);
  }

  // Where the tracked features should be in this frame's images (taken at joints q): the
  // filter's point at their exposure, less the aim's offset.
  std::array<cv::Point2d, 2> predictedFeatures(const JointVector& q) const {
    const Eigen::Vector3d expected = filter.positionAt(image_time);
    std::array<cv::Point2d, 2> predicted;
    for (int e = 0; e < 2; ++e) {
      const auto px = projectToEye(kinematics, camera(), static_cast<Eye>(e), q, expected);
      predicted[e] = px ? *px - aim.offset : aim.feature[e];
    }
    return predicted;
  }

  // A still fixation's end: its region masked for the rest of the run, the neck recentred.
  void endHold(const HeadState& state) {
    ior.add(held_point, iorAngle(held_extent_px), INFINITY, held_index);
    watchFixated(held_point, state);
    phase = Phase::Search;
    if (const auto turn = neck.afterFixation(state)) head.write(*turn);
  }

  // Hold: the eyes stay on a fixated landmark; if it turns out to move, it is pursued.
  void holdFrame(const HeadState& state, VergenceObserver* obs, StageTimes& times) {
    const JointVector& q = state.angles;
    auto t0 = Clock::now();
    const bool found = tracker.update(color, predictedFeatures(q));
    times.track_ms += msSince(t0);  // after the watch's, if any
    --hold_left;
    if (!found) return endHold(state);
    aim.follow(tracker);
    const StereoPoint p =
        triangulateLandmark(kinematics, q, camera(), toContinuousPixel(aim.position[0]),
                            toContinuousPixel(aim.position[1]));
    measureTarget(p, state.velocities);
    spdlog::debug("hold t={:.3f} ({} left): target {:.1f} deg/s {:.3f} m/s{}, |v| {:.3f}",
                  state.time, hold_left, filter.fittedAngularSpeedDegS(),
                  filter.fittedRadialSpeedMS(), filter.moving() ? " moving" : "",
                  gazeSpeedRadS(state.velocities));
    if (targetMoves()) {
      startPursuit(state, obs);
      t0 = Clock::now();
      pursuitCommand();
      times.command_ms += msSince(t0);
      return;
    }
    if (hold_left <= 0) return endHold(state);
    t0 = Clock::now();
    verge(state);
    times.command_ms += msSince(t0);
  }

  // Pursue: the target found near where the filter puts it, its point measured, the gaze sent
  // ahead of it; a catch-up saccade when the master falls behind; ended when the target is lost
  // or has stopped (then its region is masked as a fixation's is).
  void pursueFrame(const HeadState& state, VergenceObserver* obs, StageTimes& times) {
    const JointVector& q = state.angles;
    auto t0 = Clock::now();
    ++frames;
    if (depth_estimate > 0) tracker.setTemplateScale(template_depth_m / depth_estimate);
    target_seen = tracker.update(color, predictedFeatures(q));
    times.track_ms += msSince(t0);  // after the watch's, if any
    if (target_seen) {
      aim.follow(tracker);
      const StereoPoint p =
          triangulateLandmark(kinematics, q, camera(), toContinuousPixel(aim.position[0]),
                              toContinuousPixel(aim.position[1]));
      if (p.valid) depth_estimate = p.depth_m;
      noteTemplateCut();
      measureTarget(p, state.velocities);
      if (params.pursuit.recentre_frames > 0 && frames % params.pursuit.recentre_frames == 0 &&
          aim_finder.recentre(color, iorRadiusPx(), tracker, aim))
        rebase_filter = true;
      if (!std::isnan(lost_since)) pursuitEvent(obs, PursuitEvent::Kind::Reacquired, state.time);
      lost_since = NAN;
      const int m = aim.masterIndex();
      const Eigen::Vector2d uv = toContinuousPixel(aim.position[m]);
      const double error_deg =
          std::hypot(camera().horizontalAngle(uv.x()), camera().verticalAngle(uv.y())) * 180 / M_PI;
      // Once the eyes are on the target and its images sharp, the track moves inside the object
      // (its middle): a track started on a still landmark's rim, or left by the verge's re-aim
      // while the target moved away, would keep its offset from the object's middle. A template
      // track stays one: the plain inside of a far ball is a blob at the localizer's smallest,
      // which a moving ball's shading drops in and out of (s102_1 was lost five times).
      const double smear_px = gazeSpeedRadS(state.velocities) * frame.exposure_s * camera().fx;
      if (!moved_inside && error_deg < params.pursuit.acquire_deg &&
          smear_px <= params.aim.reaim_max_smear_px) {
        moved_inside = true;
        if (aim_finder.moveInside(color, iorRadiusPx(), tracker, aim, false)) rebase_filter = true;
      }
      if (!catching_up && error_deg > params.pursuit.catch_up_deg) {
        catching_up = true;
        ++summary.catch_ups;
        pursuitEvent(obs, PursuitEvent::Kind::CatchUp, state.time, "", error_deg);
      } else if (catching_up && error_deg < 0.5 * params.pursuit.catch_up_deg) {
        catching_up = false;
      }
    } else if (std::isnan(lost_since)) {
      lost_since = state.time;
      pursuitEvent(obs, PursuitEvent::Kind::Lost, state.time);
    } else if (state.time - lost_since > params.pursuit.lost_after_s) {
      return endPursuit(state, obs, "target lost", false);
    }
    if (!filter.still()) {
      still_since = NAN;
    } else if (std::isnan(still_since)) {
      still_since = state.time;
    } else if (state.time - still_since > params.pursuit.still_after_s && target_seen) {
      return endPursuit(state, obs, "target stopped", true);
    }
    t0 = Clock::now();
    pursuitCommand();
    times.command_ms += msSince(t0);
  }

  // The pursuit ends: a target that stopped is masked as a fixated region; a lost one for a while.
  void endPursuit(const HeadState& state, VergenceObserver* obs, const std::string& reason,
                  bool stopped) {
    pursuitEvent(obs, PursuitEvent::Kind::End, state.time, reason);
    const Eigen::Vector3d point = filter.positionAt(image_time);
    if (stopped) {
      ior.add(point, iorAngle(tracker.extentPx()), INFINITY, fixation_index - 1);
      watchFixated(point, state);
    } else {
      ior.addTemporary(point, iorAngle(tracker.extentPx()), state.time);
    }
    phase = Phase::Search;
  }

  // The object the tracker follows, fixated at point (still, or stopped), is watched from now.
  void watchFixated(const Eigen::Vector3d& point, const HeadState& state) {
    if (params.pursuit.enabled)
      watch.start(tracker, aim, point, image_time, state.time + params.pursuit.watch.watch_s,
                  template_depth_m);
  }

  // The watched object moves: whatever was searched or verged on is dropped, and the object is
  // pursued from where it is now (its fixation was made when it stood still).
  void pursueWatched(const HeadState& state, VergenceObserver* obs, StageTimes& times) {
    tracker.copyStateFrom(watch.tracker());
    aim = watch.aim();
    filter = watch.filter();
    template_depth_m = watch.templateDepthM();
    template_cuts = tracker.templateCuts();
    rebase_filter = false;
    frames = 0;
    target_measured = filter.positionAt(image_time);
    depth_estimate = watch.depthM();
    spdlog::debug("the watched object moves ({:.1f} deg/s, {:.2f} m/s): pursued",
                  filter.fittedAngularSpeedDegS(), filter.fittedRadialSpeedMS());
    startPursuit(state, obs);
    const auto t0 = Clock::now();
    pursuitCommand();
    times.command_ms += msSince(t0);
  }

  void stepFrame(VergenceObserver* obs) {
    StageTimes times;
    const auto t_start = Clock::now();
    auto t0 = Clock::now();
    // State first, then the images: a backend whose cameras follow the encoders (the serial
    // head with --cameras sim) renders at the angles just read, so the geometry of this frame
    // uses the angles its images were taken at.
    HeadState state = head.read();
    angles_now = state.angles;
    velocities_now = state.velocities;
    time_now = image_time = state.time;
    // A link that was down (a radio dropping out) and came back: logged; after one long enough
    // for the firmware to idle the motors the landmark's track is stale, so the search starts
    // over from what the eyes see now (the landmark is not masked: it was not at fault).
    for (LinkOutage& outage : head.takeLinkOutages()) {
      outage.ended_at_s = state.time;
      if (obs) obs->onLinkOutage(outage);
      if (phase != Phase::Search && outage.duration_s > kMotorsIdleAfterS) {
        spdlog::debug("link down {:.2f} s: the landmark is looked for again", outage.duration_s);
        phase = Phase::Search;
      }
    }
    if (summary.frames == 0) first_frame_time = state.time;
    if (!started) {
      neck.start(state);
      started = true;
    }
    summary.head_s = state.time - first_frame_time;
    head.grab(frame);
    recent_angles[summary.frames % kAngleHistory] = state.angles;
    recent_velocities[summary.frames % kAngleHistory] = state.velocities;
    // The geometry of late images is that of the angles they were exposed at: a command made of
    // an old image's offsets and today's angles would overshoot by the motion since. Their blur
    // is that of the velocities then.
    if (frame.frames_late > 0 && frame.frames_late < kAngleHistory &&
        frame.frames_late <= summary.frames) {
      const int then = (summary.frames - frame.frames_late) % kAngleHistory;
      state.angles = recent_angles[then];
      state.velocities = recent_velocities[then];
      image_time = state.time - frame.frames_late * params.control_period_s;
    }
    for (int e = 0; e < 2; ++e) color[e] = frame.eye(static_cast<Eye>(e)).color;
    times.grab_ms = msSince(t0);
    t0 = Clock::now();
    search.observe(color, kinematics, state.angles, camera(), image_time,
                   gazeSpeedRadS(state.velocities) <= params.pursuit.measure_max_gaze_speed_rad_s);
    times.saliency_ms = msSince(t0);
    const bool was_verging = phase == Phase::Verge;
    neck.countFrame();
    const bool was_pursuing = phase == Phase::Pursue;
    const bool was_holding = phase == Phase::Hold;
    const char* state_name = "search";
    bool searched = false;
    target_seen = false;
    bool watched_moves = false;
    if (phase != Phase::Pursue && watch.active()) {
      t0 = Clock::now();
      watched_moves = watch.update(color, kinematics, camera(), state.angles, state.velocities,
                                   image_time, params.pursuit.measure_max_gaze_speed_rad_s);
      times.track_ms += msSince(t0);
    }
    if (watched_moves) {
      state_name = "pursue";
      pursueWatched(state, obs, times);
    } else if (phase == Phase::Verge) {
      state_name = "verge";
      vergeFrame(state, obs, times);
    } else if (phase == Phase::Pursue) {
      state_name = "pursue";
      pursueFrame(state, obs, times);
    } else if (phase == Phase::Hold) {
      state_name = "hold";
      holdFrame(state, obs, times);
    } else if (!neck.searchWaits(state)) {
      searchFrame(state, obs, times);
      searched = true;
    } else {
      state_name = "wait";
    }
    t0 = Clock::now();
    head.wait(params.control_period_s);
    times.command_ms += msSince(t0);
    times.total_ms = msSince(t_start);
    if (obs) {
      FrameView view;
      view.frame = summary.frames;
      view.t = state.time;
      view.images = &frame;
      view.maps = searched ? &search.maps() : nullptr;
      view.regions = searched ? &search.regions() : nullptr;
      view.tracking = phase != Phase::Search;
      view.landmark[0] = aim.position[0];
      view.landmark[1] = aim.position[1];
      view.master = aim.master;
      view.depth_m = depth_estimate;
      view.times = times;
      view.state = state_name;
      view.joints = angles_now;
      view.pursuing = was_pursuing;
      view.target_seen = target_seen;
      view.target_measured = target_measured;
      view.target_predicted = target_predicted;
      for (int e = 0; e < 2; ++e)
        view.base_T_camera[e] = kinematics.baseTcamera(static_cast<Eye>(e), state.angles);
      obs->onFrame(view);
    }
    ++summary.frames;
    t_grab.add(times.grab_ms);
    if (searched) {
      t_saliency.add(times.saliency_ms);
      t_select.add(times.select_ms);
    } else if (was_verging || was_pursuing || was_holding) {
      t_track.add(times.track_ms);
    }
    t_command.add(times.command_ms);
    t_total.add(times.total_ms);
  }
};

VergenceController::VergenceController(HeadBackend& head, const HeadKinematics& kinematics,
                                       const VergenceParams& params, const SaliencyParams& saliency,
                                       RegionModulator* topdown) {
  validate(params);
  impl_ = std::make_unique<Impl>(head, kinematics, params, saliency, topdown);
}

VergenceController::~VergenceController() = default;

RunSummary VergenceController::run(int fixations, int max_frames, VergenceObserver* observer) {
  Impl& s = *impl_;
  const auto wall0 = Clock::now();
  const int target = s.summary.fixations + fixations;
  for (int k = 0; k < max_frames && s.summary.fixations < target; ++k) s.stepFrame(observer);
  s.summary.wall_s += std::chrono::duration<double>(Clock::now() - wall0).count();
  return summary();
}

RunSummary VergenceController::runFor(double seconds, VergenceObserver* observer) {
  Impl& s = *impl_;
  const auto wall0 = Clock::now();
  // Whole control frames: a run of 1 s at 20 ms is 50 frames, not 51 for the float residue. A
  // head whose frames take longer than the period (the firmware's, paced by the wall clock, when
  // the loop overruns) covers the seconds in fewer: the run ends when its clock has.
  const double period = s.params.control_period_s;
  const int frames = static_cast<int>(std::ceil(seconds / period - 1e-9));
  double first = 0;
  for (int k = 0; k < frames; ++k) {
    s.stepFrame(observer);
    if (k == 0) first = s.summary.head_s;
    if (s.summary.head_s - first + period >= seconds - 1e-9) break;
  }
  s.summary.wall_s += std::chrono::duration<double>(Clock::now() - wall0).count();
  return summary();
}

void VergenceController::step(VergenceObserver* observer) {
  const auto wall0 = Clock::now();
  impl_->stepFrame(observer);
  impl_->summary.wall_s += std::chrono::duration<double>(Clock::now() - wall0).count();
}

void VergenceController::reset() {
  Impl& s = *impl_;
  s.ior.clear();
  s.phase = Impl::Phase::Search;
  s.depth_estimate = NAN;
  s.filter = TargetFilter(s.params.pursuit.filter);
  s.aim.feature[0] = s.aim.feature[1] = s.aim.position[0] = s.aim.position[1] = cv::Point2d();
  s.aim.offset = cv::Point2d();
  s.frames = 0;
  s.neck.reset();
  s.watch.stop();
  s.search.clearMotion();
  s.started = false;
}

RunSummary VergenceController::summary() const {
  const Impl& s = *impl_;
  RunSummary out = s.summary;
  out.median = {s.t_grab.median(),  s.t_saliency.median(), s.t_select.median(),
                s.t_track.median(), s.t_command.median(),  s.t_total.median()};
  return out;
}

}  // namespace smart
