#include "sim/calibration_board.h"

#include <mujoco/mujoco.h>
#include <stdlib.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace smart {
namespace {

// The scene's text with every relative path re-rooted from the scene's folder to the copy's
// (MuJoCo 2.2 prefixes the main file's folder even to an absolute path), so that the copy loads
// from another folder. Paths inside <compiler> directories stay relative to those directories,
// which are re-rooted themselves.
std::string withPathsFrom(const std::string& xml, const std::filesystem::path& folder,
                          const std::filesystem::path& copy_folder) {
  const std::filesystem::path to = std::filesystem::absolute(copy_folder);
  auto reroot = [&](const std::filesystem::path& p) {
    const std::filesystem::path from =
        p.is_relative() ? std::filesystem::absolute(folder / p).lexically_normal() : p;
    return from.lexically_relative(to).string();
  };
  const bool has_dirs = std::regex_search(xml, std::regex(R"((meshdir|texturedir|assetdir)=)"));
  const std::regex attr(has_dirs ? R"(\b(meshdir|texturedir|assetdir)="([^"]*)\")"
                                 : R"(\b(file|meshdir|texturedir|assetdir)="([^"]*)\")");
  std::string out;
  auto begin = std::sregex_iterator(xml.begin(), xml.end(), attr);
  size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += xml.substr(last, m.position(0) - last) + m[1].str() + "=\"" +
           reroot(std::filesystem::path(m[2].str())) + "\"";
    last = m.position(0) + m.length(0);
  }
  out += xml.substr(last);
  if (has_dirs) {
    // <include file> is relative to the main file's folder whatever the compiler says.
    const std::regex include(R"(<include\s+file="([^"]*)\")");
    std::string rerooted;
    size_t at = 0;
    for (auto it = std::sregex_iterator(out.begin(), out.end(), include);
         it != std::sregex_iterator(); ++it) {
      rerooted += out.substr(at, it->position(0) - at) + "<include file=\"" +
                  reroot(std::filesystem::path((*it)[1].str())) + "\"";
      at = it->position(0) + it->length(0);
    }
    out = rerooted + out.substr(at);
  }
  return out;
}

std::string boardXml(const BoardGeometry& b) {
  std::ostringstream x;
  const double s = b.square_m;
  // White plate one square wider than the squares on every side, its face 0.5 mm behind the
  // squares' faces (z = 0, the object points' plane).
  const double x0 = -2 * s, x1 = (b.inner_cols + 1) * s, y0 = -2 * s, y1 = (b.inner_rows + 1) * s;
  x << "  <worldbody>\n    <body name=\"calibration_board\" mocap=\"true\" pos=\"0 0 -100\">\n";
  x << "      <geom name=\"calibration_plate\" type=\"box\" contype=\"0\" conaffinity=\"0\" "
    << "rgba=\"0.95 0.95 0.95 1\" size=\"" << 0.5 * (x1 - x0) << " " << 0.5 * (y1 - y0)
    << " 0.002\" pos=\"" << 0.5 * (x0 + x1) << " " << 0.5 * (y0 + y1) << " 0.0025\"/>\n";
  for (int j = -1; j < b.inner_rows; ++j)
    for (int i = -1; i < b.inner_cols; ++i) {
      if ((i + j) % 2 != 0) continue;
      x << "      <geom type=\"box\" contype=\"0\" conaffinity=\"0\" rgba=\"0.03 0.03 0.03 1\" "
        << "size=\"" << 0.5 * s << " " << 0.5 * s << " 0.00025\" pos=\"" << (i + 0.5) * s << " "
        << (j + 0.5) * s << " 0.00025\"/>\n";
    }
  x << "    </body>\n  </worldbody>\n";
  return x.str();
}

}  // namespace

std::filesystem::path writeSceneWithBoard(const std::filesystem::path& scene,
                                          const BoardGeometry& board,
                                          const std::filesystem::path& dir) {
  std::ifstream in(scene);
  require(static_cast<bool>(in), scene.string() + ": cannot read the scene");
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path folder =
      scene.parent_path().empty() ? std::filesystem::current_path() : scene.parent_path();
  std::string xml = withPathsFrom(text.str(), folder, dir);
  const size_t end = xml.rfind("</mujoco>");
  require(end != std::string::npos, scene.string() + ": no </mujoco> root element");
  xml.insert(end, boardXml(board));
  const std::filesystem::path out = dir / (scene.stem().string() + "_with_board.xml");
  writeTextAtomically(out, xml);
  return out;
}

void placeBoard(MujocoHead& head, const Eigen::Isometry3d& world_T_board) {
  const mjModel* m = head.model();
  const int body = mj_name2id(m, mjOBJ_BODY, "calibration_board");
  require(body >= 0 && m->body_mocapid[body] >= 0,
          head.sceneFile().string() + ": no mocap body 'calibration_board' (writeSceneWithBoard)");
  mjData* d = head.data();
  const int k = m->body_mocapid[body];
  const Eigen::Quaterniond q(world_T_board.linear());
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * k + i] = world_T_board.translation()[i];
  d->mocap_quat[4 * k] = q.w();
  d->mocap_quat[4 * k + 1] = q.x();
  d->mocap_quat[4 * k + 2] = q.y();
  d->mocap_quat[4 * k + 3] = q.z();
  mj_forward(m, d);
}

Eigen::Isometry3d boardFacing(const BoardGeometry& board, const Eigen::Vector3d& centre,
                              const Eigen::Vector3d& viewer, double yaw, double pitch,
                              double roll) {
  // Facing the viewer: the board's z (into the board) points away from the viewer, its x to the
  // viewer's right and its y down, as a camera looking at it would see OpenCV's axes.
  const Eigen::Vector3d z = (centre - viewer).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());  // horizontal, to the viewer's right
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitY();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // down
  Eigen::Matrix3d facing;
  facing << x, y, z;
  const Eigen::Matrix3d r = facing * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d centre_in_board(0.5 * (board.inner_cols - 1) * board.square_m,
                                        0.5 * (board.inner_rows - 1) * board.square_m, 0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = centre - r * centre_in_board;
  return t;
}

SceneWithBoard::SceneWithBoard(const std::filesystem::path& scene, const BoardGeometry& board) {
  std::string pattern = (std::filesystem::temp_directory_path() / "smart_calib_XXXXXX").string();
  require(mkdtemp(pattern.data()) != nullptr,
          "cannot make a temporary folder in " + std::filesystem::temp_directory_path().string());
  folder_ = pattern;
  try {
    file_ = writeSceneWithBoard(scene, board, folder_);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
    throw;
  }
}

SceneWithBoard::~SceneWithBoard() {
  std::error_code ec;
  std::filesystem::remove_all(folder_, ec);
}

BoardGeometry boardGeometry(const ChessboardSpec& board) {
  BoardGeometry g;
  g.inner_cols = board.inner_corners.width;
  g.inner_rows = board.inner_corners.height;
  g.square_m = board.square_m;
  return g;
}

}  // namespace smart
