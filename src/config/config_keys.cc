// The keys of every stage's parameters: name, one-line meaning and range, in the order
// `smart config` prints them. Adding a field to a parameter struct means adding its line here.
#include "config/config_keys.h"

#include <string>

namespace smart {
namespace {

void visitBlob(ParamVisitor& v, BlobParams& p) {
  v.integer("step_tolerance", p.step_tolerance, "colour step allowed between neighbouring pixels",
            0, 255);
  v.number("min_area_px", p.min_area_px, "smaller blobs have too few pixels for a centroid", 1,
           1e6);
  v.number("max_area_fraction", p.max_area_fraction,
           "a blob larger than this share of the image is background", 1e-4, 1);
  v.flag("cut_correspondence", p.cut_correspondence,
         "a face cut by an occluder in one eye: the middle of what both see, not the centroids");
}

void visitScanPath(ParamVisitor& v, ScanPathParams& p) {
  v.number("ior_radius_fraction", p.ior_radius_fraction,
           "IOR disc radius, share of the smaller image side", 0.01, 0.5);
  std::string shape(iorShapeName(p.ior_shape));
  v.text("ior_shape", shape, "what IOR masks: the disc, or the disc and the proto-object",
         {"disc", "proto-object"});
  p.ior_shape = parseIorShape(shape);
  v.number("proto_object_share", p.proto_object_share,
           "proto-object: share of the winner's value its region keeps", 0.01, 1);
  v.number("min_saliency", p.min_saliency, "winner-take-all stops at or below this SM value", 0, 1);
  v.integer("max_modulation_retries", p.max_modulation_retries,
            "top-down: re-choices of the winner per region", 0, 100);
  v.integer("modulation_candidates", p.modulation_candidates,
            "top-down: strongest candidates whose gains are asked first", 0, 100);
}

void visitMotion(ParamVisitor& v, MotionParams& p) {
  v.flag("enabled", p.enabled, "add the motion map M to SM (closed loop only)");
  v.number("weight", p.weight, "SM += weight * M", 0, 10);
  v.number("baseline_s", p.baseline_s, "compare with the newest frames at least 1 and 2 of it old",
           0.005, 1);
  v.number("max_age_s", p.max_age_s, "and at most this old (>= 2 baseline_s), else no motion map",
           0.01, 5);
  v.number("min_difference", p.min_difference, "intensity change taken for noise and shading", 0,
           1);
  v.number("registration_px", p.registration_px,
           "misregistration (map pixels) whose change at an edge is not motion", 0, 10);
  v.number("max_translation_m", p.max_translation_m,
           "a frame taken farther from the optical centre (parallax) is no reference", 0, 1);
  v.number("full_difference", p.full_difference,
           "change above min_difference that gives the full map", 1e-3, 1);
}

void visitSaliency(ParamVisitor& v, SaliencyParams& p) {
  std::string model(saliencyModelName(p.model));
  v.text("model", model, "integration of the maps (Fig. 11): I+C+O, +S, or ICA filters (Eq. 1)",
         {"ico", "icos", "icos-ica"});
  p.model = parseSaliencyModel(model);
  std::string filters = p.ica_filter_file.string();
  v.text("ica_filter_file", filters, "ICA filters for icos-ica (empty: the shipped default)");
  p.ica_filter_file = filters;
  v.flag("symmetry_figure_gate", p.symmetry_figure_gate,
         "gate the symmetry axes by figure and ground (not in the paper)");
  v.enter("scan_path", "the IOR scan path (section 2.2)");
  visitScanPath(v, p.scan_path);
  v.leave();
  v.enter("motion", "the motion conspicuity map (not in the paper): what moves draws attention");
  visitMotion(v, p.motion);
  v.leave();
}

void visitIcaTraining(ParamVisitor& v, IcaTrainingOptions& p) {
  v.integer("patch_size", p.patch_size, "filter side in map pixels (odd)", 1, 31);
  v.integer("components", p.components, "filters in the bank (SM cost grows with it)", 1, 256);
  v.integer("patches_per_image", p.patches_per_image, "patches sampled per training image", 1,
            100000);
  v.count("seed", p.seed, "patch positions and FastICA's start");
}

void visitMemory(ParamVisitor& v, MemoryParams& p) {
  v.enter("art", "fuzzy ART of a new memory (Eqs. 2-4)");
  v.number("choice_alpha", p.art.choice_alpha, "alpha of Eq. 2", 1e-9, 10);
  v.number("vigilance", p.art.vigilance, "rho of Eq. 3: the least match that resonates", 0, 1);
  v.number("learning_rate", p.art.learning_rate, "eta of Eq. 4; 1 is fast learning", 1e-6, 1);
  v.leave();
  v.enter("gain", "how the memory modulates the saliency map");
  v.number("reinforcement", p.gain.reinforcement, "preferred, perfect match: gain 1 + this", 0,
           100);
  v.number("inhibition", p.gain.inhibition, "refused, perfect match: gain 1 - this", 0, 1);
  v.number("preference_margin", p.gain.preference_margin,
           "how much closer to the preferred memory a region must be", 0, 1);
  v.number("recognition_vigilance", p.gain.recognition_vigilance,
           "vigilance when judging a region (negative: the learning vigilance)", -1, 1);
  v.leave();
}

void visitLandmark(ParamVisitor& v, LandmarkParams& p) {
  v.integer("master_regions", p.master_regions, "master regions considered per selection", 1, 64);
  v.integer("slave_regions", p.slave_regions, "slave regions compared with each", 1, 64);
  v.number("y_threshold_fraction", p.y_threshold_fraction,
           "|y_master - y_slave| limit, share of the image height", 0, 1);
  v.number("verify_min_ncc", p.verify_min_ncc, "colour NCC that verifies a slave candidate", -1, 1);
  v.number("consistency_px", p.consistency_px, "left-right check: the match back within this", 0,
           100);
  v.number("min_uniqueness", p.min_uniqueness, "best NCC minus the runner-up elsewhere", 0, 2);
  v.number("epipolar_tolerance_px", p.epipolar_tolerance_px,
           "the match this near the epipolar segment", 0.1, 1000);
  v.number("min_contrast", p.min_contrast, "grey-level std dev a master patch needs", 0, 255);
  v.number("min_depth_m", p.min_depth_m, "nearest plausible triangulated depth", 0, 1000);
  v.number("max_depth_m", p.max_depth_m, "farthest plausible triangulated depth", 0, 1e6);
  v.enter("blob", "plain faces compared by their blobs");
  visitBlob(v, p.blob);
  v.leave();
  v.number("tau_m", p.tau_m, "stereo SM time constant: S * exp(-z / tau) (section 2.4)", 1e-3,
           kUnbounded);
}

void visitTracker(ParamVisitor& v, TrackerParams& p) {
  v.integer("template_half_min", p.template_half_min, "template half side to start with, px", 1,
            200);
  v.integer("template_half_max", p.template_half_max, "largest template half side, px", 1, 400);
  v.number("template_min_contrast", p.template_min_contrast, "grey-level std dev a template needs",
           0, 255);
  v.integer("search_x", p.search_x, "horizontal search around the prediction, px", 1, 1000);
  v.integer("search_y", p.search_y, "vertical search around the prediction, px", 1, 1000);
  v.number("min_ncc", p.min_ncc, "below this score the landmark is lost", -1, 1);
  v.integer("reanchor_structure_shift_px", p.reanchor_structure_shift_px,
            "a template re-anchored inside an object, shifted this far along x or y...", 1, 100);
  v.number("reanchor_max_self_ncc", p.reanchor_max_self_ncc,
           "...matches itself at most this well (else it cannot localise the object)", -1, 1);
  v.number("coast_min_gaze_speed_rad_s", p.coast_min_gaze_speed_rad_s,
           "a landmark lost while a gaze turns faster is coasted on", 0, kUnbounded);
  v.integer("coast_max_frames", p.coast_max_frames, "frames in a row a lost landmark is coasted", 0,
            100);
  v.number("blob_reseed_box_share", p.blob_reseed_box_share,
           "a blob not found at its prediction is looked for this share of its box around it "
           "(0: not)",
           0, 2);
  v.enter("blob", "plain faces tracked as blobs");
  visitBlob(v, p.blob);
  v.leave();
}

void visitObjectCentre(ParamVisitor& v, ObjectCentreParams& p) {
  v.integer("max_difference", p.max_difference, "agreement: largest 3x3 mean colour difference", 0,
            255);
  v.integer("min_contrast", p.min_contrast, "a difference this large at the other disparities", 0,
            255);
  v.integer("shift_px", p.shift_px, "the other disparities compared with, px", 1, 50);
  v.integer("min_pixels", p.min_pixels, "fewer disparity-specific pixels: no estimate", 1, 100000);
  v.number("smooth_sigma_px", p.smooth_sigma_px, "blur before the silhouette is grown", 0, 20);
  v.integer("fill_step", p.fill_step, "colour step within one silhouette, per channel", 0, 255);
  v.integer("min_silhouette_side_px", p.min_silhouette_side_px,
            "thinner grown regions are an edge's band", 1, 100);
  v.integer("band_search_px", p.band_search_px, "an edge band's sides searched this far", 0, 100);
  v.flag("merge_segments", p.merge_segments, "take in adjacent regions with an edge at its depth");
  v.integer("min_own_edge_pixels", p.min_own_edge_pixels,
            "specific pixels a merged region's edge needs", 0, 100000);
  v.number("min_own_edge_share", p.min_own_edge_share, "...and this share of its edge", 0, 1);
  v.number("max_merge_ratio", p.max_merge_ratio, "a merged region at most this many times larger",
           0, 1000);
  v.integer("merge_rounds", p.merge_rounds, "rounds of merging", 0, 100);
  v.integer("merge_reach_px", p.merge_reach_px, "a region this near is adjacent, px", 0, 100);
}

void visitVergence(ParamVisitor& v, VergenceParams& p) {
  v.number("control_period_s", p.control_period_s, "one control frame (grab, compute, command)",
           1e-3, 1);
  v.enter("search", "LandmarkSearch");
  v.integer("regions", p.search.regions, "regions taken from each eye's scan path per frame", 1,
            64);
  v.leave();
  ConvergenceParams& c = p.convergence;
  v.enter("convergence", "ConvergenceMonitor: when both eyes are on the aimed point");
  v.integer("max_frames", c.max_frames, "a landmark not converged by then is given up", 1, 10000);
  v.number("horizontal_deg", c.horizontal_deg, "both eyes' horizontal error within this", 0, 10);
  v.number("vertical_deg", c.vertical_deg, "the master's vertical error within this", 0, 10);
  v.number("settled_velocity_rad_s", c.settled_velocity_rad_s, "eyes and neck pan slower than this",
           0, 100);
  v.integer("hunting_frames", c.hunting_frames,
            "frames an eye hunting within a pixel counts as on target", 0, 1000);
  v.integer("approach_frames", c.approach_frames, "after this many frames...", 1, 10000);
  v.number("approach_deg", c.approach_deg, "...still this far off: given up", 0, 180);
  v.leave();
  AcceptanceParams& a = p.acceptance;
  v.enter("acceptance", "FixationAcceptance: the tests of a converged point");
  v.number("min_ncc", a.min_ncc, "final verification: both eyes' views agree this well", -1, 1);
  v.flag("require_silhouette", a.require_silhouette, "a bounded silhouette around the point");
  v.number("rim_share", a.rim_share,
           "farther from the middle than this share of its radius: "
           "near the rim, the aim moves (inf: never)",
           1e-6, kUnbounded);
  v.number("silhouette_at_choice_beyond_m", a.silhouette_at_choice_beyond_m,
           "landmarks farther than this are tested when chosen (inf: never)", 0, kUnbounded);
  v.leave();
  AimParams& m = p.aim;
  v.enter("aim", "ObjectAim: where on the object the eyes verge");
  v.flag("at_object_centre", m.at_object_centre, "verge on the object's middle");
  v.number("object_window_ior_radii", m.object_window_ior_radii,
           "window half side searched at the choice, IOR radii", 0.05, 10);
  v.flag("reaim_near_convergence", m.reaim_near_convergence, "find the middle again near it");
  v.number("reaim_within_deg", m.reaim_within_deg, "...once both eyes are this close", 0, 180);
  v.number("reaim_max_smear_px", m.reaim_max_smear_px,
           "...and the turn smears the images less over their exposure (inf: any)", 0, kUnbounded);
  v.number("reaim_window_ior_radii", m.reaim_window_ior_radii,
           "window half side there and for the acceptance tests, IOR radii", 0.05, 10);
  v.flag("reanchor_inside", m.reanchor_inside, "move a template track inside the object");
  v.number("reanchor_inside_radius", m.reanchor_inside_radius,
           "its template within this share of the silhouette's radius", 0.01, 1);
  v.leave();
  v.enter("ior", "HeadIor: inhibition of return in head coordinates");
  v.number("rejected_s", p.ior.rejected_s, "how long a rejected candidate stays masked", 0,
           kUnbounded);
  v.number("return_depth_ratio", p.ior.return_depth_ratio,
           "a converged point this near a fixated region's depth is a return", 0, 10);
  v.leave();
  NeckParams& n = p.neck;
  v.enter("neck", "NeckPolicy: recentring, waiting for the neck, stall turns");
  v.number("recenter_deg", n.recenter_deg, "the neck takes over an eye turn beyond this", 0, 180);
  v.integer("stalled_frames", n.stalled_frames, "frames without a fixation before a turn", 1,
            1000000);
  v.numbers("stall_pans_deg", n.stall_pans_deg, "neck pans of successive stall turns", -180, 180);
  v.number("stall_same_pose_deg", n.stall_same_pose_deg, "a stall pose this near is skipped", 0,
           180);
  v.number("search_max_speed_rad_s", n.search_max_speed_rad_s,
           "the search waits while the neck pans faster (inf: never)", 1e-9, kUnbounded);
  v.number("search_max_turn_deg", n.search_max_turn_deg,
           "...or is farther from its target (inf: never)", 1e-9, kUnbounded);
  v.integer("search_max_wait_frames", n.search_max_wait_frames,
            "...for at most this many frames per target", 0, 1000000);
  v.leave();
  v.enter("landmark", "LandmarkSelector: master/slave choice and verification (section 2.4)");
  visitLandmark(v, p.landmark);
  v.leave();
  v.enter("tracker", "LandmarkTracker: the landmark followed in both eyes while verging");
  visitTracker(v, p.tracker);
  v.leave();
  v.enter("object_centre", "ObjectCentreFinder: the object under the landmark");
  visitObjectCentre(v, p.object_centre);
  v.leave();
  PursuitParams& u = p.pursuit;
  v.enter("pursuit", "pursuit of a fixated target that moves (docs/PURSUIT.md)");
  v.flag("enabled", u.enabled, "follow a moving target; off: every landmark is taken as still");
  v.number("measure_max_gaze_speed_rad_s", u.measure_max_gaze_speed_rad_s,
           "points taken while the gaze turns faster restart the motion test", 0, kUnbounded);
  v.integer("hold_frames", u.hold_frames,
            "after a still fixation the eyes stay this many frames (a slow move shows)", 0, 1000);
  v.number("acquire_deg", u.acquire_deg, "a moving landmark is acquired within this", 0, 10);
  v.integer("acquire_frames", u.acquire_frames, "...for this many frames in a row", 1, 1000);
  v.number("lead_s", u.lead_s, "commands aim this far ahead of the frame's read, s", 0, 1);
  v.number("tilt_lead_s", u.tilt_lead_s, "...the neck tilt this far, s", 0, 1);
  v.integer("recentre_frames", u.recentre_frames,
            "the aim moves onto the object's middle every this many frames (0: never)", 0, 100000);
  v.number("neck_share_deg", u.neck_share_deg,
           "the neck takes over a gaze farther than this from it", 0, 180);
  v.number("catch_up_deg", u.catch_up_deg, "a master error beyond this is a catch-up saccade", 0,
           180);
  v.number("lost_after_s", u.lost_after_s, "lost longer than this: the pursuit ends", 0,
           kUnbounded);
  v.number("still_after_s", u.still_after_s, "still longer than this: the pursuit ends", 0,
           kUnbounded);
  FixationWatchParams& w = u.watch;
  v.enter("watch", "FixationWatch: the last still fixation's object watched for motion");
  v.number("watch_s", w.watch_s, "how long after its fixation it is watched, s (0: not)", 0,
           kUnbounded);
  v.integer("max_misses", w.max_misses, "missed this many frames in a row: the watch ends", 1,
            100000);
  v.number("margin_px", w.margin_px, "looked for this far inside both images (px at 320 wide)", 0,
           160);
  v.leave();
  TargetFilterParams& f = u.filter;
  v.enter("filter", "TargetFilter: the target's position and velocity (Kalman)");
  v.number("angular_acceleration_deg_s2", f.angular_acceleration_deg_s2,
           "process noise: angular acceleration, deg/s^2/sqrt(Hz)", 1e-6, 1e6);
  v.number("radial_acceleration_m_s2", f.radial_acceleration_m_s2,
           "process noise: radial acceleration, m/s^2/sqrt(Hz)", 1e-6, 1e4);
  v.number("direction_sigma_deg", f.direction_sigma_deg, "a measured point's direction error", 1e-6,
           10);
  v.number("range_sigma_per_m2", f.range_sigma_per_m2, "its range error per squared metre", 1e-6,
           10);
  v.number("min_speed_deg_s", f.min_speed_deg_s, "moving: faster than this across the view", 0,
           1e4);
  v.number("min_radial_m_s", f.min_radial_m_s, "...or than this in depth", 0, 100);
  v.number("moving_sigmas", f.moving_sigmas, "...by this many standard deviations", 0, 100);
  v.integer("min_updates", f.min_updates, "...after this many points", 1, 1000);
  v.integer("confirm_updates", f.confirm_updates, "...on this many points in a row", 1, 1000);
  v.leave();
  v.leave();
}

}  // namespace

void visitCameraModel(ParamVisitor& v, CameraModelParams& p) {
  v.text("preset", p.preset, "the preset these values started from (a name for records)");
  v.number("focal_error", p.focal_error, "fx/f0 - 1 and fy/f0 - 1 drawn per eye in [-a, a]", 0,
           0.5);
  v.number("principal_offset_px", p.principal_offset_px,
           "cx, cy offsets from the image centre drawn per eye in [-a, a], pixels", 0, 100);
  v.number("k1", p.k1, "radial distortion r^2 (Brown-Conrady, OpenCV's k1)", -2, 2);
  v.number("k2", p.k2, "radial distortion r^4", -2, 2);
  v.number("k3", p.k3, "radial distortion r^6", -2, 2);
  v.number("p1", p.p1, "tangential distortion p1", -0.1, 0.1);
  v.number("p2", p.p2, "tangential distortion p2", -0.1, 0.1);
  v.number("distortion_spread", p.distortion_spread,
           "per-eye relative spread of k1..k3 (uniform +-), of p1, p2 absolute +-|p|", 0, 1);
  v.number("read_noise_sigma", p.read_noise_sigma, "sensor read noise, grey levels", 0, 64);
  v.number("shot_noise_gain", p.shot_noise_gain, "photon noise: variance per grey level of signal",
           0, 10);
  v.number("vignetting", p.vignetting, "brightness lost at the image corner, share", 0, 0.95);
  v.number("exposure_difference", p.exposure_difference,
           "the eyes' exposure gains 1 +- a/2 (one brighter, one darker)", 0, 1);
  v.number("white_balance_difference", p.white_balance_difference,
           "per eye and channel gain 1 +- a/2", 0, 1);
  v.number("exposure_time_s", p.exposure_time_s, "exposure: motion blur from the eye's rotation", 0,
           0.2);
  v.integer("latency_frames", p.latency_frames,
            "control frames between an exposure and its delivery", 0, 10);
  v.number("zero_offset_max_deg", p.zero_offset_max_deg,
           "each eye's encoder zero offset drawn in [-a, a], degrees", 0, 10);
  v.number("vertical_misalignment_max_deg", p.vertical_misalignment_max_deg,
           "each eye's pitch offset drawn in [-a/2, a/2], degrees", 0, 10);
  v.count("seed", p.seed, "the draw of both eyes' values from the above");
}

void visitParams(ParamVisitor& v, SmartConfig& c) {
  v.enter("camera", "the images the cameras deliver");
  v.integer("width", c.camera.width, "image width, pixels", 16, 4096);
  v.integer("height", c.camera.height, "image height, pixels", 16, 4096);
  v.enter("model", "simulated eyes: lens, sensor, mounting and latency (docs/CAMERAS.md)");
  visitCameraModel(v, c.camera.model);
  v.leave();
  v.leave();
  v.enter("head", "the head's geometry where the model does not give it");
  v.number("baseline_m", c.head.baseline_m, "distance between the eyes, metres", 0.01, 2);
  v.leave();
  v.enter("saliency", "the bottom-up saliency map (section 2.2)");
  visitSaliency(v, c.saliency);
  v.leave();
  v.enter("ica_training", "learning the ICA filters of Eq. 1 (smart ica-train)");
  visitIcaTraining(v, c.ica_training);
  v.leave();
  v.enter("memory", "the preference/refusal memory (section 2.3)");
  visitMemory(v, c.memory);
  v.leave();
  v.enter("vergence", "the closed loop (sections 2.4 and 3)");
  visitVergence(v, c.vergence);
  v.leave();
}

}  // namespace smart
