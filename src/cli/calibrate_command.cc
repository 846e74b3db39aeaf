// `smart calibrate`: stereo calibration from chessboard pairs, from image files (--images, --list),
// grabbed live from two cameras (--cameras) or rendered in the simulator through a camera model
// (--scene S --camera typical); with --head (simulator) also each eye's encoder zero offset and
// pitch offset. Prints what it found and writes the calibration.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <opencv2/calib3d.hpp>
#include <optional>

#include "backends/backend_factory.h"
#include "backends/live_head_calibration.h"
#include "calibration/calibration_file.h"
#include "calibration/chessboard.h"
#include "calibration/head_calibration.h"
#include "calibration/image_pairs.h"
#include "calibration/stereo_calibration.h"
#include "calibration/view_collector.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "config/smart_config.h"
#include "core/error.h"
#include "head/head_defaults.h"
#include "sim/calibration_board.h"
#include "sim/simulated_calibration.h"
#include "video_stereo_source.h"

namespace smart::cli {
namespace {

struct CalibrateArgs {
  std::string images, list, cameras, out, board = "9x6";
  double square_m = 0.025;
  int min_views = 6;
  int views = 0;  // 0: 20 from cameras, 40 in the simulator (what its cx, cy bars need)
  double timeout_s = 120;
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  bool free_k3 = false, zero_tangent = false;
  // The simulator: a scene, a camera model, the board's random poses, the head calibration.
  std::string scene, camera = "ideal", image_dir;
  uint64_t camera_seed = 0, seed = 1;
  double baseline_m = kDefaultBaselineM;
  bool head = false;
  // --head on a running head: the stereo calibration to add the offsets to, and the backend.
  std::string calibration, backend = "serial", port;
  int baud = kDefaultBaud;
  std::vector<double> distances_m = {0.55, 0.75, 1.0, 1.4};
};

std::string fixedText(double value, int decimals) { return cv::format("%.*f", decimals, value); }

// --out: a file name in a folder that exists, checked before any work.
void requireOutFile(const std::string& out_text) {
  namespace fs = std::filesystem;
  const fs::path out(out_text);
  const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::error_code ec;
  require(fs::is_directory(folder, ec),
          "--out " + out_text + ": the folder " + folder.string() + " does not exist");
  require(!fs::is_directory(out, ec), "--out " + out_text + ": is a folder, expected a file name");
}

// --head --calibration FILE: the command line's own mistakes, before the head is driven.
void requireLiveHeadArgs(const CalibrateArgs& a) {
  require(a.images.empty() && a.list.empty(),
          "calibrate --head --calibration: the views come from the head, not --images or --list");
  require(a.backend == "serial" || a.backend == "sim",
          "--backend '" + a.backend + "': expected serial or sim");
  require(a.backend == "sim" || !a.port.empty(), "--backend serial needs --port DEV");
  const bool simulated = a.backend == "sim" || a.cameras.empty() || a.cameras == "sim";
  require(!simulated || !a.scene.empty(),
          "calibrate --head: rendered cameras (--backend sim or --cameras sim) need --scene FILE");
  require(simulated || a.scene.empty(),
          "calibrate --head: --scene is for rendered cameras; real ones (--cameras " + a.cameras +
              ") see the real board");
  require(a.distances_m.size() >= 2, "--distances: give at least 2 distances");
}

// The command line's own mistakes, before any image is read or camera opened.
void requireCalibrateArgs(const CalibrateArgs& a) {
  requireOutFile(a.out);
  if (a.head && !a.calibration.empty()) return requireLiveHeadArgs(a);
  const int modes = !a.images.empty() + !a.list.empty() + !a.cameras.empty() + !a.scene.empty();
  require(modes == 1,
          "calibrate: give exactly one of --images DIR, --list FILE, --cameras L,R, "
          "--scene FILE");
  require(!a.head || !a.scene.empty(),
          "calibrate: --head needs --calibration FILE (the stereo calibration of the head's "
          "cameras) or the simulator (--scene); docs/CALIBRATION.md");
  require(a.min_views >= 2, "--min-views " + std::to_string(a.min_views) + ": expected at least 2");
  std::error_code ec;
  if (!a.scene.empty()) {
    require(std::filesystem::is_regular_file(a.scene, ec), "--scene " + a.scene + ": no such file");
    require(a.views >= a.min_views, "--views " + std::to_string(a.views) +
                                        " is below --min-views " + std::to_string(a.min_views));
  }
  if (!a.cameras.empty()) {
    require(a.cameras.find(',') != std::string::npos,
            "--cameras '" + a.cameras + "': expected LEFT,RIGHT video device indices or paths");
    require(a.views >= a.min_views, "--views " + std::to_string(a.views) +
                                        " is below --min-views " + std::to_string(a.min_views));
    require(a.timeout_s > 0, "--timeout " + cv::format("%g", a.timeout_s) + ": expected > 0 s");
    require(a.width > 0 && a.height > 0, "--width, --height: expected > 0");
  }
}

// Grabs pairs from two cameras until options.views pairs show the board in both images, each at
// least 0.5 s after the last and moved by more than 5 % of the width from every kept one.
BoardViews collectCameraViews(const CalibrateArgs& a, const ChessboardSpec& board) {
  const std::unique_ptr<StereoSource> cameras =
      makeVideoStereoSource({a.cameras, a.width, a.height});
  ViewCollectorOptions options;
  options.views = a.views;
  BoardViewCollector collector(cv::Size(a.width, a.height), options);
  std::cerr << "calibrate: show the " << board.text()
            << " board to both cameras, at varied distances and tilts, into the corners; "
            << a.views << " views wanted\n";
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  StereoFrame frame;
  double last_status_s = 0;
  while (!collector.done()) {
    const double t = elapsed();
    if (t >= a.timeout_s)
      throw SmartError("cameras " + a.cameras + ": only " + std::to_string(collector.kept()) +
                       " of " + std::to_string(a.views) + " views with the board in both images " +
                       "after " + cv::format("%g", a.timeout_s) +
                       " s (--timeout); nothing written");
    try {
      cameras->grab(JointVector::Zero(), t, frame);
    } catch (const SmartError& e) {
      throw SmartError(std::string(e.what()) + " after " + std::to_string(collector.kept()) +
                       " of " + std::to_string(a.views) + " views; nothing written");
    }
    if (!collector.wantsPairAt(t)) continue;
    const auto left = findChessboard(frame.left.color, board);
    const auto right = findChessboard(frame.right.color, board);
    const BoardViewCollector::Verdict verdict = collector.offer(t, left, right);
    if (verdict == BoardViewCollector::Verdict::kKept) {
      collector.addColours(frame.left.color, frame.right.color, *left, *right, board);
      std::cerr << "calibrate: view " << collector.kept() << "/" << a.views << " kept at "
                << fixedText(t, 1) << " s\n";
    } else if (t - last_status_s >= 2) {
      last_status_s = t;
      const char* seen = left && right ? "both cameras"
                         : left        ? "the left camera only"
                         : right       ? "the right camera only"
                                       : "neither camera";
      std::cerr << "calibrate: " << collector.kept() << "/" << a.views << " views; "
                << (verdict == BoardViewCollector::Verdict::kNotMoved
                        ? std::string("move the board: it is where a kept view had it")
                        : std::string("board seen by ") + seen)
                << "\n";
    }
  }
  return collector.views();
}

double medianRms(std::vector<double> values) {
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

void printReport(const StereoCalibration& c, const StereoCalibrationReport& r,
                 const BoardViews& views, const ChessboardSpec& board) {
  std::cout << "calibrated " << c.image_width << "x" << c.image_height << " from " << c.source
            << ", board " << board.text() << " inner corners, square " << board.square_m << " m\n";
  std::cout << "views: " << c.views << " used, " << views.skipped.size() << " skipped\n";
  for (const std::string& s : views.skipped) std::cout << "  skipped " << s << "\n";
  std::cout << "camera        fx        fy        cx        cy        k1        k2        p1"
               "        p2  mono rms px\n";
  const std::pair<const char*, int> eyes[] = {{"left ", 0}, {"right", 1}};
  for (const auto& [name, e] : eyes) {
    const cv::Matx33d& K = e == 0 ? c.K_left : c.K_right;
    const cv::Mat& D = e == 0 ? c.D_left : c.D_right;
    std::cout << name << "    "
              << cv::format("%9.2f %9.2f %9.2f %9.2f", K(0, 0), K(1, 1), K(0, 2), K(1, 2))
              << cv::format(" %9.5f %9.5f %9.5f %9.5f", D.at<double>(0), D.at<double>(1),
                            D.at<double>(2), D.at<double>(3))
              << cv::format(" %12.3f", r.mono_rms_px[e]) << "\n";
  }
  cv::Vec3d axis_angle;
  cv::Rodrigues(c.R, axis_angle);
  std::cout << "baseline " << fixedText(c.baseline(), 4) << " m, T ["
            << cv::format("%.4f, %.4f, %.4f", c.T[0], c.T[1], c.T[2]) << "] m, rotation "
            << fixedText(cv::norm(axis_angle) * 180 / CV_PI, 2) << " deg\n";
  std::cout << "right camera's colours to the left's (BGR): gain "
            << cv::format("%.3f %.3f %.3f", c.right_gain[0], c.right_gain[1], c.right_gain[2])
            << ", offset "
            << cv::format("%.1f %.1f %.1f", c.right_offset[0], c.right_offset[1], c.right_offset[2])
            << " from " << views.colour_views << " views of the board's squares\n";
  std::cout << "stereo rms " << fixedText(c.rms_px, 4) << " px over " << c.views << " views\n";
  std::vector<double> worst;
  for (const cv::Vec2d& v : r.per_view_rms_px) worst.push_back(std::max(v[0], v[1]));
  const double median = medianRms(worst);
  std::cout << "per-view rms px (left, right); '<-' marks a view above twice the median:\n";
  for (size_t i = 0; i < r.per_view_rms_px.size(); ++i) {
    const std::string name = i < views.names.size() ? views.names[i] : "";
    std::cout << cv::format("  %3zu %7.3f %7.3f  ", i + 1, r.per_view_rms_px[i][0],
                            r.per_view_rms_px[i][1])
              << name << (worst[i] > 2 * median ? "  <-" : "") << "\n";
  }
}

// ---------------------------------------------------------------------------------------------
// Where every mode ends: the views of the board, whichever way they were collected, become the
// calibration. THE SIMULATOR MODES PLUG IN HERE: --scene (chessboards rendered in MuJoCo) builds
// BoardViews and a source ("simulator scene X camera typical seed 1") and calls
// calibrateAndReport; --head then sets c.has_head, zero_offset_deg, pitch_offset_deg before
// writeCalibration. Nothing is written when anything before the write fails.
StereoCalibration calibrateAndReport(const BoardViews& views, const std::string& source,
                                     const CalibrateArgs& a, const ChessboardSpec& board) {
  StereoCalibrationOptions options;
  options.min_views = a.min_views;
  options.fix_k3 = !a.free_k3;
  options.zero_tangent = a.zero_tangent;
  StereoCalibrationReport report;
  StereoCalibration c = calibrateStereo(views, board, options, &report);
  c.created = utcTimestamp();
  c.source = source + " (" + std::to_string(c.views) + " of " +
             std::to_string(std::max(views.offered, c.views)) + " pairs)";
  printReport(c, report, views, board);
  return c;
}
// ---------------------------------------------------------------------------------------------

// The head calibration's figures, and, in the simulator, the truth they should have found.
void printHeadReport(const HeadCalibrationResult& h, const CameraPairTruth* truth) {
  std::cout << "head: " << h.views << " views of the board on the midline\n";
  std::cout << "eye    zero offset deg (spread)   pitch offset deg (spread)";
  if (truth) std::cout << "   true zero   true pitch";
  std::cout << "\n";
  for (int e = 0; e < 2; ++e) {
    std::cout << (e == 0 ? "left " : "right")
              << cv::format("  %9.4f (%6.4f)          %9.4f (%6.4f)", h.zero_offset_deg[e],
                            h.zero_offset_spread_deg[e], h.pitch_offset_deg[e],
                            h.pitch_offset_spread_deg[e]);
    if (truth)
      std::cout << cv::format("   %9.4f   %10.4f", truth->eye[e].zero_offset_rad * 180 / CV_PI,
                              truth->eye[e].pitch_offset_rad * 180 / CV_PI);
    std::cout << "\n";
  }
}

// --scene: boards rendered at random poses through the camera model (and, with --head, at known
// places on the midline); the calibration is made from their corners only, as from real images.
void runSimulatedCalibration(const CalibrateArgs& a, const ChessboardSpec& board) {
  SimulatedCalibrationOptions o;
  o.scene = a.scene;
  o.width = a.width;
  o.height = a.height;
  o.baseline_m = a.baseline_m;
  o.camera = loadCameraModel(a.camera);
  if (a.camera_seed != 0) o.camera.seed = a.camera_seed;
  o.board = board;
  o.views = a.views;
  o.seed = a.seed;
  o.head = a.head;
  o.image_dir = a.image_dir;
  if (!o.image_dir.empty()) std::filesystem::create_directories(o.image_dir);
  const SimulatedCalibrationViews views = renderCalibrationViews(o, [](int found, int wanted) {
    std::cerr << "calibrate: view " << found << "/" << wanted << "\n";
  });
  const std::string source = "simulator scene " + a.scene + " camera " + o.camera.preset +
                             " seed " + std::to_string(o.camera.seed);
  StereoCalibration c = calibrateAndReport(views.stereo, source, a, board);
  // The truth the views were rendered with (none for the ideal camera), for the report only.
  const CameraPairTruth* truth = views.truth.eye[0].lens.pinhole.fx > 0 ? &views.truth : nullptr;
  if (a.head) {
    const HeadCalibrationResult h = calibrateHead(c, views.kinematics, board, views.head);
    printHeadReport(h, truth);
    c.has_head = true;
    for (int e = 0; e < 2; ++e) {
      c.zero_offset_deg[e] = h.zero_offset_deg[e];
      c.pitch_offset_deg[e] = h.pitch_offset_deg[e];
    }
  }
  writeCalibration(a.out, c);
  std::cout << "wrote " << a.out << "\n";
}

// --head --calibration FILE: the head driven through its backend onto the board at each distance
// (a person puts it there when asked; in a rendered scene the program does), the offsets added
// to the stereo calibration and written to --out.
void runLiveHeadCalibration(const CalibrateArgs& a, const ChessboardSpec& board) {
  StereoCalibration c = readCalibration(a.calibration);
  BackendOptions bo;
  bo.backend = a.backend;
  bo.port = a.port;
  bo.baud = a.baud;
  bo.cameras = a.cameras.empty() ? "sim" : a.cameras;
  bo.width = c.image_width;
  bo.height = c.image_height;
  bo.baseline = c.baseline();
  bo.camera = loadCameraModel(a.camera);
  if (a.camera_seed != 0) bo.camera.seed = a.camera_seed;
  // Raw images: the offsets are found through the calibration's own lens model.
  bo.calibration.clear();
  std::optional<SceneWithBoard> scene;
  if (!a.scene.empty()) {
    scene.emplace(a.scene, boardGeometry(board));
    bo.scene = scene->file().string();
  }
  Backend backend = makeBackend(bo);
  LiveHeadCalibrationOptions o;
  o.distances_m = a.distances_m;
  const BoardPrompt prompt = [&](int view, int views, double d, const std::string& problem) {
    if (!problem.empty()) std::cerr << "calibrate: " << problem << "\n";
    std::cerr << "calibrate: view " << view << "/" << views << ": put the board square to the "
              << "head, its centre on the midline at the eyes' height, " << fixedText(d, 3)
              << " m in front of the point between the eyes; Enter when it is there, q to stop\n";
    std::string line;
    return static_cast<bool>(std::getline(std::cin, line)) && line != "q";
  };
  const HeadCalibrationResult h = calibrateHeadLive(
      backend, c, board, o, prompt,
      [](const std::string& line) { std::cerr << "calibrate: " << line << "\n"; });
  printHeadReport(h, nullptr);
  c.has_head = true;
  for (int e = 0; e < 2; ++e) {
    c.zero_offset_deg[e] = h.zero_offset_deg[e];
    c.pitch_offset_deg[e] = h.pitch_offset_deg[e];
  }
  c.source += "; head calibrated on " + backend.head->name() + " backend " + utcTimestamp();
  writeCalibration(a.out, c);
  std::cout << "wrote " << a.out << "\n";
}

void runCalibrate(CalibrateArgs a) {
  if (a.views == 0) a.views = a.scene.empty() ? 20 : 40;
  requireCalibrateArgs(a);
  const ChessboardSpec board = ChessboardSpec::parse(a.board, a.square_m);
  if (a.head && !a.calibration.empty()) return runLiveHeadCalibration(a, board);
  namespace fs = std::filesystem;
  BoardViews views;
  std::string source;
  if (!a.images.empty()) {
    source = "images " + fs::absolute(a.images).lexically_normal().string();
    views = findBoardViews(listImagePairs(a.images), board, "--images " + a.images);
  } else if (!a.list.empty()) {
    source = "image list " + fs::absolute(a.list).lexically_normal().string();
    views = findBoardViews(readImageList(a.list), board, "--list " + a.list);
  } else if (!a.cameras.empty()) {
    source = "cameras " + a.cameras;
    views = collectCameraViews(a, board);
  } else {
    return runSimulatedCalibration(a, board);
  }
  const StereoCalibration c = calibrateAndReport(views, source, a, board);
  writeCalibration(a.out, c);
  std::cout << "wrote " << a.out << "\n";
}

}  // namespace

void registerCalibrateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "calibrate", "Stereo calibration from chessboard pairs (image files or two live cameras)");
  auto args = std::make_shared<CalibrateArgs>();
  cmd->add_option("--images", args->images,
                  "Folder of pairs left<suffix>.jpg/png and right<suffix>.jpg/png");
  cmd->add_option("--list", args->list,
                  "OpenCV image list (like stereo_calib.xml): left and right names alternating, "
                  "relative to the list's folder");
  cmd->add_option("--cameras", args->cameras,
                  "Two video devices LEFT,RIGHT (indices or paths): grab pairs live");
  cmd->add_option("--board", args->board, "Inner corners of the chessboard, COLSxROWS")
      ->default_val("9x6");
  cmd->add_option("--square", args->square_m, "Side of one square, metres (measure it)")
      ->default_val(0.025);
  cmd->add_option("--out", args->out, "Calibration file to write (YAML)")
      ->required()
      ->check(outputFile());
  cmd->add_option("--min-views", args->min_views, "Fewest usable pairs to calibrate from")
      ->default_val(6);
  cmd->add_option("--views", args->views,
                  "--cameras, --scene: pairs to collect with the board in both (default 20 from "
                  "cameras, 40 in the simulator)");
  cmd->add_option("--timeout", args->timeout_s, "--cameras: give up after this many seconds")
      ->default_val(120);
  cmd->add_option("--width", args->width, "--cameras, --scene: image width in pixels")
      ->default_val(kDefaultImageWidth);
  cmd->add_option("--height", args->height, "--cameras, --scene: image height in pixels")
      ->default_val(kDefaultImageHeight);
  cmd->add_flag("--free-k3", args->free_k3, "Estimate k3 too (default: k3 = 0)");
  cmd->add_flag("--zero-tangent", args->zero_tangent, "Fix the tangential distortion p1 p2 at 0");
  cmd->add_option("--scene", args->scene,
                  "Simulator: boards rendered in this scene at random poses in front of the head");
  cmd->add_option("--camera", args->camera,
                  "--scene: camera model of the eyes (ideal, typical, harsh or a JSON file)")
      ->default_val("ideal");
  cmd->add_option("--camera-seed", args->camera_seed,
                  "--scene: seed of the camera pair's draw (0: the model's own seed)");
  cmd->add_option("--seed", args->seed, "--scene: seed of the board's poses")->default_val(1);
  cmd->add_option("--baseline", args->baseline_m, "--scene: distance between the eyes, m")
      ->default_val(kDefaultBaselineM);
  cmd->add_flag("--head", args->head,
                "--scene: also the head calibration: each eye's encoder zero offset and pitch "
                "offset from the board at known distances on the midline");
  cmd->add_option("--save-images", args->image_dir, "--scene: write every view's pair here");
  cmd->add_option("--calibration", args->calibration,
                  "--head on a running head: the stereo calibration of its cameras (smart "
                  "calibrate), to which the offsets are added; --out gets the result")
      ->check(CLI::ExistingFile);
  cmd->add_option("--backend", args->backend,
                  "--head --calibration: the head, serial (the firmware) or sim")
      ->default_val("serial");
  cmd->add_option("--port", args->port, "--backend serial: serial device of the head");
  cmd->add_option("--baud", args->baud, "--backend serial: baud rate")->default_val(kDefaultBaud);
  cmd->add_option("--distances", args->distances_m,
                  "--head --calibration: the board's distances from the point between the eyes, "
                  "m")
      ->delimiter(',')
      ->default_str("0.55,0.75,1.0,1.4");
  cmd->callback([args] { runCalibrate(*args); });
}

}  // namespace smart::cli
