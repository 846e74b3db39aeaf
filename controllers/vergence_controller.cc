#include "controllers/vergence_controller.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "controllers/convergence.h"
#include "core/error.h"
#include "stereo/zero_disparity.h"

namespace smart {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

int eyeIndex(Eye e) { return static_cast<int>(e); }

// Rejected or lost candidates are masked only for a while (the scene or the view may change);
// fixated ones for the rest of the run.
struct IorPoint {
  Eigen::Vector3d base_point;
  double angular_radius;
  double expires = INFINITY;  // backend time
  int fixation = -1;          // the fixation's index, for a fixated one
};

}  // namespace

struct VergenceController::Impl {
  HeadBackend& head;
  HeadKinematics kinematics;
  VergenceParams params;
  SaliencyParams saliency_params;
  RegionModulator* topdown;
  std::vector<SaliencyMapBuilder> builders;  // one per eye (each keeps its own buffers)
  std::array<SaliencyMaps, 2> maps;
  std::array<ScanPath, 2> scans;
  std::array<EyeRegions, 2> regions;
  std::array<cv::Mat, 2> color;  // headers over frame's images
  StereoFrame frame;
  LandmarkSelector selector;
  std::vector<IorPoint> ior;
  JointLimits limits;

  // Tracking state of the landmark being verged on.
  bool tracking = false;
  LandmarkTracker tracker;
  ZeroDisparityFilter zero_disparity;
  ObjectCentreFinder object_centre;
  // The figure-and-ground test's: an edge's blurred band is not a silhouette (the object, if
  // any, is on one side of it).
  ObjectCentreFinder silhouette_finder{[] {
    ObjectCentreParams p;
    p.resolve_edge_bands = true;
    return p;
  }()};
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();      // head-base frame
  Eigen::Vector3d chosen_point = Eigen::Vector3d::Zero();  // the landmark when it was chosen
  Eye master = Eye::Left;
  double start_time = 0;
  int frames = 0;
  double saliency = 0, stereo_saliency = 0;
  cv::Point2d feature[2];     // the tracked landmark in each eye
  cv::Point2d aim_offset;     // from the landmark to where the eyes verge (the object's middle)
  bool reaimed = false;       // the aim was checked once the eyes came close (see track)
  bool aimed_beside = false;  // converged beside the object once; the aim moved (see track)
  bool rim_moved = false;     // ...or near its rim (VergenceParams::rim_share)
  cv::Point2d position[2];    // where the eyes verge: feature + aim_offset
  double depth_estimate = NAN;
  // Each eye's horizontal errors (degrees) on the frames since the landmark was chosen or the
  // aim last moved, newest last (see VergenceParams::hunting_frames).
  std::array<std::vector<double>, 2> error_history;
  double neck_pan_target = 0;          // held while verging on one landmark
  int frames_since_fixation = 0;       // or since the last stall turn
  int stalls = 0;                      // stalled searches since the last fixation
  int waited_frames = 0;               // search frames skipped in a row for the neck's turn
  double unreached_neck_target = NAN;  // a neck target the search stopped waiting for

  int fixation_index = 0;
  double first_frame_time = 0;
  bool started = false;  // false until the first frame (and after a reset): the neck is taken as is
  RunSummary summary;
  std::vector<double> t_grab, t_saliency, t_select, t_track, t_command, t_total;

  Impl(HeadBackend& h, const HeadKinematics& k, const VergenceParams& p, const SaliencyParams& s,
       RegionModulator* td)
      : head(h),
        kinematics(k),
        params(p),
        saliency_params(s),
        topdown(td),
        selector(p.landmark),
        tracker(p.tracker) {
    builders.emplace_back(s);
    builders.emplace_back(s);
    limits = head.limits();
  }

  const PinholeCamera& camera() const { return frame.left.camera; }

  // Masks a place for the rest of the run; the disc is at least the scan path's IOR radius and
  // covers `extent_px` (the fixated object) when that is larger.
  void addIor(const Eigen::Vector3d& base_point, double extent_px = 0, double expires = INFINITY,
              int fixation = -1) {
    ior.push_back({base_point, std::atan(std::max(iorRadiusPx(), 1.2 * extent_px) / camera().fx),
                   expires, fixation});
  }
  // The fixated region (IOR for the rest of the run) that a point seen from the eye's camera
  // falls in: within its disc and at its depth (within return_depth_ratio), else null. A
  // landmark chosen outside every disc can still end there: the aim moves onto its object's
  // middle, and an object larger than the disc has spots outside it.
  const IorPoint* fixatedRegionAt(Eye eye, const JointVector& q, const Eigen::Vector3d& point) {
    const Eigen::Vector3d from = kinematics.baseTcamera(eye, q).translation();
    for (const IorPoint& r : ior)
      if (r.fixation >= 0 && liesInFixatedRegion(from, point, r.base_point, r.angular_radius,
                                                 params.return_depth_ratio))
        return &r;
    return nullptr;
  }
  // The scan path's IOR radius in image pixels (before the first search: a sixth of the height).
  double iorRadiusPx() const {
    return scans[0].iorRadius() > 0 ? scans[0].iorRadius() : camera().height / 6.0;
  }
  void addTemporaryIor(const Eigen::Vector3d& base_point, double now) {
    addIor(base_point, 0, now + params.rejected_ior_s);
  }
  // When everything is masked the search has run out: forget the temporary masks first, then
  // the oldest fixation.
  void relieveIor() {
    const size_t before = ior.size();
    std::erase_if(ior, [](const IorPoint& p) { return std::isfinite(p.expires); });
    if (ior.size() == before && !ior.empty()) ior.erase(ior.begin());
  }

  // A point along the master's line of sight through an image position, at a nominal distance:
  // the IOR of a region that has no depth (rejected, lost).
  Eigen::Vector3d pointAlongSight(Eye eye, const JointVector& q, cv::Point2d index_px,
                                  double dist) const {
    const Eigen::Vector2d uv = toContinuousPixel(index_px);
    const Eigen::Vector3d ray = camera().ray(uv.x(), uv.y()).normalized();
    return kinematics.baseTcamera(eye, q) * (dist * ray);
  }

  std::optional<cv::Point2d> projectToEye(Eye eye, const JointVector& q,
                                          const Eigen::Vector3d& p) const {
    const Eigen::Vector3d pc = kinematics.baseTcamera(eye, q).inverse() * p;
    if (pc.z() <= 0.05) return std::nullopt;
    return toIndexPixel(camera().project(pc));
  }

  // Joint targets that centre position[] in each eye: exact pinhole angles, the neck tilt
  // centring the master's view vertically. The neck pan target is not changed here: the eyes'
  // targets take off what the neck has still to turn towards it, so the two do not fight when
  // the neck lags behind (the real head's neck is slow and its angles arrive late over the link).
  void commandTowards(const HeadState& state) {
    const JointVector& q = state.angles;
    JointVector target = q;
    const Eigen::Vector2d uv_l = toContinuousPixel(position[0]),
                          uv_r = toContinuousPixel(position[1]);
    target[2] = q[2] - camera().horizontalAngle(uv_l.x());
    target[3] = q[3] - camera().horizontalAngle(uv_r.x());
    const Eigen::Vector2d uv_m = master == Eye::Left ? uv_l : uv_r;
    target[1] = q[1] + camera().verticalAngle(uv_m.y());
    target[0] = neck_pan_target;
    target[2] -= neck_pan_target - q[0];
    target[3] -= neck_pan_target - q[0];
    head.write(limits.clamp(target));
  }

  // After a fixation, the neck pan takes over a large eye turn (the eyes counter-rotate), so the
  // landmarks stay near the centre of the field; the neck moves while the search goes on, as a
  // head catches up after the eyes.
  void recentreNeck(const HeadState& state) {
    const JointVector& q = state.angles;
    const double version = 0.5 * (q[2] + q[3]);
    if (std::abs(version) <= params.neck_recenter_deg * M_PI / 180.0) return;
    JointVector target = q;
    target[0] += version;
    target[2] -= version;
    target[3] -= version;
    target = limits.clamp(target);
    head.write(target);
    neck_pan_target = target[0];
  }

  // Whether the search waits this frame for the neck (VergenceParams::search_max_neck_speed_rad_s
  // and the two after it).
  bool neckStillTurning(const HeadState& state) {
    if (std::abs(state.velocities[0]) > params.search_max_neck_speed_rad_s) return true;
    const bool far =
        std::abs(neck_pan_target - state.angles[0]) * 180 / M_PI > params.search_max_neck_turn_deg;
    if (!far || neck_pan_target == unreached_neck_target) {
      waited_frames = 0;
      return false;
    }
    if (++waited_frames <= params.search_max_wait_frames) return true;
    unreached_neck_target = neck_pan_target;  // not waited for again
    waited_frames = 0;
    return false;
  }

  void emitRejection(VergenceObserver* obs, const HeadState& state, Eye eye,
                     const AttendedRegion& region, const std::string& reason, double ncc) {
    ++summary.rejections;
    if (obs) obs->onRejection({state.time, eye, region, reason, ncc});
  }

  void search(const HeadState& state, VergenceObserver* obs, StageTimes& times) {
    const JointVector& q = state.angles;
    auto t0 = Clock::now();
    std::erase_if(ior, [&](const IorPoint& p) { return p.expires <= state.time; });
    for (int e = 0; e < 2; ++e) {
      builders[e].compute(frame.eye(static_cast<Eye>(e)).color, maps[e]);
      scans[e].reset(maps[e], saliency_params.scan_path, topdown);
      for (const IorPoint& p : ior) {
        const auto px = projectToEye(static_cast<Eye>(e), q, p.base_point);
        if (px) scans[e].inhibit(*px, camera().fx * std::tan(p.angular_radius));
      }
      regions[e].regions.clear();
      for (int k = 0; k < params.search_regions; ++k) {
        auto r = scans[e].next();
        if (!r) break;
        regions[e].regions.push_back(*r);
      }
    }
    times.saliency_ms = msSince(t0);
    t0 = Clock::now();
    LandmarkSelection selection = selector.select(color, regions, kinematics, q, camera());
    for (const RejectedCandidate& r : selection.rejected) {
      emitRejection(obs, state, r.master, r.region, r.reason, r.best_ncc);
      addTemporaryIor(pointAlongSight(r.master, q, {r.region.x, r.region.y}, 1.5), state.time);
    }
    if (regions[0].regions.empty() && regions[1].regions.empty()) relieveIor();
    if (selection.landmark) {
      startTracking(*selection.landmark, state, obs);
    } else if (frames_since_fixation >= params.stalled_frames) {
      // The first stall since a fixation turns home; the next ones look around from there, the
      // neck panned to each of stall_pans_deg in turn (eyes parallel, tilt level).
      // A turn to where the head already is would only repeat the search that stalled: the
      // next pose is taken instead (the run starts at home, so its first stall looks aside).
      const auto& pans = params.stall_pans_deg;
      const auto pose = [&](int stall) {
        JointVector turn = JointVector::Zero();
        turn[0] = (pans.empty() ? 0.0 : pans[stall % pans.size()]) * M_PI / 180;
        return limits.clamp(turn);
      };
      JointVector turn = pose(stalls);
      if (pans.size() > 1 &&
          (turn - q).cwiseAbs().maxCoeff() < params.stall_same_pose_deg * M_PI / 180)
        turn = pose(++stalls);
      spdlog::debug("no fixation for {} frames: turning to neck pan {:.0f} deg",
                    frames_since_fixation, turn[0] * 180 / M_PI);
      ++stalls;
      frames_since_fixation = 0;
      neck_pan_target = turn[0];
      head.write(turn);
    }
    times.select_ms = msSince(t0);
  }

  // Where the eyes should verge relative to the tracked landmark: on the middle of its object
  // when that can be told (see ObjectCentre), else on the landmark itself. The landmark stays
  // what is tracked (the salient spot has the texture or edge that localises well); the offset
  // is kept in pixels, which hold while the eyes turn by a few degrees at a fixed depth.
  cv::Point2d objectCentreOffset(const StereoLandmark& l) {
    // A plain face's blob centroid is its middle already.
    if (!params.aim_at_object_centre || tracker.mode() == LandmarkTracker::Mode::Blob)
      return {0, 0};
    const int mi = eyeIndex(l.master);
    const ObjectCentre c = objectAround(l.master, l.position, params.object_window_ior_radii);
    if (!c.valid) return {0, 0};
    spdlog::debug("aiming at the object's centre, ({:.1f}, {:.1f}) px from the landmark ({} px)",
                  c.master.x - l.position[mi].x, c.master.y - l.position[mi].y, c.pixels);
    return c.master - l.position[mi];
  }

  // The object under a point seen in both eyes (`at` per eye, `m` the master), looked for in a
  // window of `window_ior_radii` IOR radii around it (ObjectCentreFinder), its silhouette grown
  // in a window of fill_half_px (0: twice as large).
  ObjectCentre objectAround(Eye m, const cv::Point2d (&at)[2], double window_ior_radii,
                            int fill_half_px = 0, ObjectCentreFinder* finder = nullptr) {
    const int mi = eyeIndex(m), si = 1 - mi;
    return (finder ? *finder : object_centre)
        .find(color[mi], color[si], at[mi], at[si],
              static_cast<int>(std::lround(window_ior_radii * iorRadiusPx())), fill_half_px);
  }

  // The tracked landmark (feature[]) and the aimed point (position[] = feature + aim_offset).
  void updatePositions() {
    for (int e = 0; e < 2; ++e) {
      feature[e] = tracker.position(e);
      position[e] = feature[e] + aim_offset;
    }
  }

  // The figure-and-ground test's object: looked for in the re-aim window around `at`, its
  // silhouette grown in the whole image (a near object is large).
  ObjectCentre silhouetteAround(Eye m, const cv::Point2d (&at)[2]) {
    return objectAround(m, at, params.reaim_window_ior_radii,
                        std::max(camera().width, camera().height), &silhouette_finder);
  }

  // The aimed point in eye m lies within rim_share of silhouette c's radius of its middle.
  bool nearMiddle(const ObjectCentre& c, Eye m) const {
    const cv::Point2d d = c.master - position[eyeIndex(m)];
    return std::hypot(d.x, d.y) <= params.rim_share * c.radius_px;
  }

  // The fixation's figure-and-ground test (see track), made when a landmark is chosen: a landmark
  // with no bounded silhouette around it (a floor's checkers, a wall's edge) is not worth the
  // frames of verging on it.
  bool boundedAround(const StereoLandmark& l) {
    const ObjectCentre c = silhouetteAround(l.master, l.position);
    return c.valid && c.filled;
  }

  void startTracking(const StereoLandmark& l, const HeadState& state, VergenceObserver* obs) {
    std::string reason;
    if (!tracker.start(color, l, &reason)) {
      emitRejection(obs, state, l.master, l.master_region, reason, l.ncc);
      addTemporaryIor(l.point.base_point, state.time);
      return;
    }
    if (params.require_silhouette && l.point.depth_m > params.silhouette_at_choice_beyond_m &&
        !boundedAround(l)) {
      emitRejection(obs, state, l.master, l.master_region, "no bounded object around the candidate",
                    l.ncc);
      addTemporaryIor(l.point.base_point, state.time);
      return;
    }
    tracking = true;
    master = l.master;
    estimate = l.point.base_point;
    chosen_point = l.point.base_point;
    depth_estimate = l.point.depth_m;
    aim_offset = objectCentreOffset(l);
    reaimed = false;
    aimed_beside = false;
    rim_moved = false;
    for (auto& h : error_history) h.clear();
    updatePositions();
    saliency = l.saliency;
    stereo_saliency = l.stereo_saliency;
    start_time = state.time;
    frames = 0;
    commandTowards(state);
  }

  void abandon(const HeadState& state, VergenceObserver* obs, const std::string& reason,
               double ncc) {
    AttendedRegion r;
    r.x = position[eyeIndex(master)].x;
    r.y = position[eyeIndex(master)].y;
    emitRejection(obs, state, master, r, reason, ncc);
    ++summary.abandoned;
    addTemporaryIor(estimate, state.time);
    tracking = false;
  }

  void track(const HeadState& state, VergenceObserver* obs, StageTimes& times) {
    const JointVector& q = state.angles;
    auto t0 = Clock::now();
    ++frames;
    std::array<cv::Point2d, 2> predicted;
    for (int e = 0; e < 2; ++e) {
      const auto px = projectToEye(static_cast<Eye>(e), q, estimate);
      predicted[e] = px ? *px : feature[e];
    }
    const bool found = tracker.update(color, predicted);
    const double ncc[2] = {tracker.score(0), tracker.score(1)};
    updatePositions();
    times.track_ms = msSince(t0);
    if (!found) {
      abandon(state, obs, "landmark lost while verging", std::min(ncc[0], ncc[1]));
      return;
    }
    // The tracked landmark's point predicts where to look for it next frame; the aimed point's
    // is the fixation's depth.
    const StereoPoint tracked = triangulateLandmark(
        kinematics, q, camera(), toContinuousPixel(feature[0]), toContinuousPixel(feature[1]));
    if (tracked.valid) estimate = tracked.base_point;
    const StereoPoint p = triangulateLandmark(
        kinematics, q, camera(), toContinuousPixel(position[0]), toContinuousPixel(position[1]));
    if (p.valid) depth_estimate = p.depth_m;
    const double deg = 180.0 / M_PI;
    const double e_l = camera().horizontalAngle(toContinuousPixel(position[0]).x()) * deg;
    const double e_r = camera().horizontalAngle(toContinuousPixel(position[1]).x()) * deg;
    const double e_v =
        camera().verticalAngle(toContinuousPixel(position[eyeIndex(master)]).y()) * deg;
    // Hunting by whole pixels (VergenceParams::hunting_frames).
    const double pixel_deg = std::atan(1.0 / camera().fx) * deg;
    const double e_h[2] = {e_l, e_r};
    bool on_target[2], hunting[2];
    for (int e = 0; e < 2; ++e) {
      error_history[e].push_back(e_h[e]);
      hunting[e] = huntsAcrossZero(error_history[e], params.hunting_frames, pixel_deg);
      on_target[e] = std::abs(e_h[e]) < params.converged_deg || hunting[e];
    }
    // Settled: the eyes and the neck pan have stopped (they move the horizontal errors, held to
    // a fraction of a pixel); the neck tilt, whose servo approaches slowly, may still be moving
    // if the vertical error stays within bounds over the next control period at its speed.
    const JointVector& v = state.velocities;
    const double tilt_next_deg = std::abs(e_v) + std::abs(v[1]) * params.control_period_s * deg;
    // A hunting eye moves back and forth by a pixel: it is never still, and need not be.
    const bool settled = std::abs(v[0]) < params.settled_velocity_rad_s &&
                         (std::abs(v[2]) < params.settled_velocity_rad_s || hunting[0]) &&
                         (std::abs(v[3]) < params.settled_velocity_rad_s || hunting[1]) &&
                         tilt_next_deg < params.converged_vertical_deg;
    spdlog::debug(
        "track t={:.3f} frame {} err L {:.3f} R {:.3f} V {:.3f} deg, ncc {:.2f}/{:.2f}, |v| "
        "{:.3f}, depth {:.3f}",
        state.time, frames, e_l, e_r, e_v, ncc[0], ncc[1], state.velocities.cwiseAbs().maxCoeff(),
        depth_estimate);
    // Close to the landmark the object is near both eyes' centres, seen alike: its middle is
    // found again there (and for a plain face too, whose blob may have taken in a shadow), and
    // the aim moves onto it. The salient spot often sits on a silhouette, where the axes would
    // pass beside the object onto the background.
    if (params.reaim_near_convergence && !reaimed && std::abs(e_l) < params.reaim_within_deg &&
        std::abs(e_r) < params.reaim_within_deg) {
      reaimed = true;
      const int mi = eyeIndex(master);
      const ObjectCentre c = objectAround(master, position, params.reaim_window_ior_radii);
      const cv::Point2d d = c.valid ? c.master - position[mi] : cv::Point2d();
      const double moved = std::hypot(d.x, d.y);
      bool changed = false;
      if (c.valid && moved < iorRadiusPx()) {
        // The track moves inside the object when its middle has texture: a template within
        // half the silhouette's radius holds no background (LandmarkTracker::reanchorInside).
        const std::array<cv::Point2d, 2> middle = {position[0] + d, position[1] + d};
        const int inside_half = static_cast<int>(params.reanchor_inside_radius * c.radius_px);
        if (params.reanchor_inside && tracker.reanchorInside(color, master, middle, inside_half)) {
          spdlog::debug(
              "re-anchored inside the object, template half {} px, moved ({:.1f}, "
              "{:.1f}) px",
              inside_half, d.x, d.y);
          aim_offset = {0, 0};
          changed = true;
        } else if (moved > 1.0) {
          spdlog::debug("re-aimed by ({:.1f}, {:.1f}) px onto the object's middle", d.x, d.y);
          aim_offset += d;
          changed = true;
        }
      }
      if (changed) {
        for (auto& h : error_history) h.clear();
        updatePositions();
        t0 = Clock::now();
        commandTowards(state);
        times.command_ms += msSince(t0);
        return;
      }
    }
    if (on_target[0] && on_target[1] && std::abs(e_v) < params.converged_vertical_deg && settled &&
        p.valid) {
      if (std::min(ncc[0], ncc[1]) < params.fixate_min_ncc) {
        abandon(state, obs, "the two eyes' views differ after vergence", std::min(ncc[0], ncc[1]));
        return;
      }
      // The axes must meet on the object: when its silhouette is found around the aimed point
      // and the point is not on it, the eyes verge beside the object (on the wall behind, at
      // the object's depth); the aim moves onto the silhouette's middle once, else the landmark
      // is given up. A point on the silhouette but near its rim (farther from the middle than
      // rim_share of its radius) moves there too: the other eye's axis, a pixel or two off,
      // passes beside a rim onto the background. After that move the slave eye's axis must be
      // near its own silhouette's middle too, else the eyes are on two different outlines.
      const int mi = eyeIndex(master);
      const ObjectCentre here = silhouetteAround(master, position);
      const bool bounded = here.valid && here.filled;
      if (params.require_silhouette && !bounded) {
        abandon(state, obs, "no bounded object around the fixated point", std::min(ncc[0], ncc[1]));
        return;
      }
      const bool beside = bounded && !here.landmark_on_silhouette;
      const bool near_rim = bounded && here.landmark_on_silhouette && !nearMiddle(here, master);
      if (beside && aimed_beside) {
        abandon(state, obs, "the axes pass beside the object", std::min(ncc[0], ncc[1]));
        return;
      }
      if ((beside || near_rim) && !aimed_beside) {
        aimed_beside = true;
        rim_moved = near_rim;
        const cv::Point2d d = here.master - position[mi];
        spdlog::debug("axes {} the object: aim moved by ({:.1f}, {:.1f}) px",
                      near_rim ? "near the rim of" : "beside", d.x, d.y);
        aim_offset += d;
        for (auto& h : error_history) h.clear();
        updatePositions();
        commandTowards(state);
        return;
      }
      // Inhibition of return holds for where the eyes end up, not only for where the landmark
      // was chosen: a fixation inside a fixated region is a return. The chosen spot joins that
      // region's IOR, so that it is not chosen again.
      if (const IorPoint* r = fixatedRegionAt(master, q, p.base_point)) {
        const std::string reason =
            fmt::format("returns to fixation #{}'s region (inhibition of return)", r->fixation);
        addIor(chosen_point);
        abandon(state, obs, reason, std::min(ncc[0], ncc[1]));
        return;
      }
      // The same in the slave eye: both axes must meet the object.
      const Eye slave = master == Eye::Left ? Eye::Right : Eye::Left;
      const ObjectCentre there = silhouetteAround(slave, position);
      if (rim_moved && !(there.valid && there.filled && there.landmark_on_silhouette &&
                         nearMiddle(there, slave))) {
        abandon(state, obs, "the slave eye's axis is not on the object's middle",
                std::min(ncc[0], ncc[1]));
        return;
      }
      if (there.valid && there.filled && !there.landmark_on_silhouette) {
        abandon(state, obs, "the slave eye's axis passes beside the object",
                std::min(ncc[0], ncc[1]));
        return;
      }
      FixationEvent f;
      f.index = fixation_index++;
      f.t = state.time;
      f.master = master;
      f.frames = frames;
      // Both times are sums of physics steps: round away their float residue (10 frames of
      // 20 ms are 200 ms, not 200.0000000003).
      f.convergence_s = std::round((state.time - start_time) * 1e6) * 1e-6;
      f.joints = q;
      f.depth_m = p.depth_m;
      f.fig9_case = p.top_view.fig9_case;
      f.base_point = p.base_point;
      f.ncc[0] = ncc[0];
      f.ncc[1] = ncc[1];
      f.saliency = saliency;
      f.stereo_saliency = stereo_saliency;
      f.position[0] = position[0];
      f.position[1] = position[1];
      ++summary.fixations;
      // IOR covers the converged region: what the tracker followed, the surface around it that
      // has zero disparity, or the object's disparity-specific pixels around it (ObjectCentre),
      // whichever is larger (the last two up to 1.5 IOR radii). A disc smaller than the object
      // lets another spot of the same object be the next landmark.
      const ZeroDisparityRegion zdr =
          zero_disparity.region(color[0], color[1], position[0], position[1]);
      const double ior_px = scans[0].iorRadius();
      // The silhouette found around the fixated point (here) reaches this far from it; the
      // disparity-specific pixels in a wider window too, when they reach farther.
      const ObjectCentre object = objectAround(master, position, 1.5);
      auto reach = [&](const ObjectCentre& c) {
        return c.valid ? c.radius_px +
                             std::hypot(c.master.x - position[mi].x, c.master.y - position[mi].y)
                       : 0.0;
      };
      const double object_px = std::max(reach(here), reach(object));
      const double extent =
          std::max(tracker.extentPx(),
                   std::min(std::max(zdr.valid ? zdr.radius_px : 0.0, object_px), 1.5 * ior_px));
      addIor(p.base_point, extent, INFINITY, f.index);
      spdlog::debug(
          "fixation at base ({:.3f}, {:.3f}, {:.3f}) extent {:.1f} px (zdr {:.1f}, silhouette "
          "{:.1f} px, wider window: {} {:.1f} px), mode {}",
          p.base_point.x(), p.base_point.y(), p.base_point.z(), extent, zdr.radius_px,
          here.radius_px,
          object.valid ? (object.filled ? "silhouette" : "specific pixels") : "none",
          object.radius_px, tracker.mode() == LandmarkTracker::Mode::Blob ? "blob" : "template");
      tracking = false;
      frames_since_fixation = 0;
      stalls = 0;
      recentreNeck(state);
      if (obs) obs->onFixation(f);
      return;
    }
    if (frames >= params.approach_frames &&
        std::max(std::abs(e_l), std::abs(e_r)) > params.approach_deg) {
      abandon(state, obs,
              fmt::format("not approaching: {} frames and still {:.2f} deg off", frames,
                          std::max(std::abs(e_l), std::abs(e_r))),
              std::min(ncc[0], ncc[1]));
      return;
    }
    if (frames >= params.max_frames_per_fixation) {
      abandon(state, obs, "not converged within " + std::to_string(frames) + " frames",
              std::min(ncc[0], ncc[1]));
      return;
    }
    t0 = Clock::now();
    commandTowards(state);
    times.command_ms += msSince(t0);
  }

  void stepFrame(VergenceObserver* obs) {
    StageTimes times;
    const auto t_start = Clock::now();
    auto t0 = Clock::now();
    // State first, then the images: a backend whose cameras follow the encoders (the serial
    // head with --cameras sim) renders at the angles just read, so the geometry of this frame
    // uses the angles its images were taken at.
    const HeadState state = head.read();
    if (summary.frames == 0) first_frame_time = state.time;
    if (!started) {
      neck_pan_target = state.angles[0];
      started = true;
    }
    summary.head_s = state.time - first_frame_time;
    head.grab(frame);
    for (int e = 0; e < 2; ++e) color[e] = frame.eye(static_cast<Eye>(e)).color;
    times.grab_ms = msSince(t0);
    const bool was_tracking = tracking;
    ++frames_since_fixation;
    bool searched = false;
    if (tracking) {
      track(state, obs, times);
    } else if (!neckStillTurning(state)) {
      search(state, obs, times);
      searched = true;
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
      view.maps = searched ? &maps : nullptr;
      view.regions = searched ? &regions : nullptr;
      view.tracking = tracking;
      view.landmark[0] = position[0];
      view.landmark[1] = position[1];
      view.master = master;
      view.depth_m = depth_estimate;
      view.times = times;
      obs->onFrame(view);
    }
    ++summary.frames;
    t_grab.push_back(times.grab_ms);
    if (searched) {
      t_saliency.push_back(times.saliency_ms);
      t_select.push_back(times.select_ms);
    } else if (was_tracking) {
      t_track.push_back(times.track_ms);
    }
    t_command.push_back(times.command_ms);
    t_total.push_back(times.total_ms);
  }
};

VergenceController::VergenceController(HeadBackend& head, const HeadKinematics& kinematics,
                                       const VergenceParams& params, const SaliencyParams& saliency,
                                       RegionModulator* topdown)
    : impl_(std::make_unique<Impl>(head, kinematics, params, saliency, topdown)) {
  require(params.control_period_s > 0 && params.control_period_s <= 1,
          "vergence: control period must be in (0, 1] s");
  require(params.max_frames_per_fixation >= 1, "vergence: max frames per fixation must be >= 1");
  require(params.search_max_neck_speed_rad_s > 0 && params.search_max_neck_turn_deg > 0,
          "vergence: the neck speed and turn the search waits for must be > 0 (infinity: never)");
  require(params.search_max_wait_frames >= 0,
          "vergence: the frames the search waits for the neck must be >= 0");
  require(params.rim_share > 0, "vergence: rim_share must be > 0 (infinity: never)");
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

void VergenceController::step(VergenceObserver* observer) {
  const auto wall0 = Clock::now();
  impl_->stepFrame(observer);
  impl_->summary.wall_s += std::chrono::duration<double>(Clock::now() - wall0).count();
}

void VergenceController::reset() {
  Impl& s = *impl_;
  s.ior.clear();
  s.tracking = false;
  s.depth_estimate = NAN;
  s.position[0] = s.position[1] = cv::Point2d();
  s.feature[0] = s.feature[1] = cv::Point2d();
  s.aim_offset = cv::Point2d();
  s.frames = 0;
  s.frames_since_fixation = 0;
  s.stalls = 0;
  s.waited_frames = 0;
  s.unreached_neck_target = NAN;
  s.started = false;
}

RunSummary VergenceController::summary() const {
  const Impl& s = *impl_;
  RunSummary out = s.summary;
  out.median = {median(s.t_grab),  median(s.t_saliency), median(s.t_select),
                median(s.t_track), median(s.t_command),  median(s.t_total)};
  return out;
}

}  // namespace smart
