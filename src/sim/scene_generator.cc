#include "sim/scene_generator.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "head/head_defaults.h"

namespace smart {
namespace {

constexpr double kEyeHeight = 1.20;                   // models/smart_head.xml: eyes at z = 1.20 m
constexpr double kEyeForward = 0.03;                  // and x = 0.03 m at zero neck pan
constexpr double kBaseline = kDefaultBaselineM;       // default eye separation
constexpr double kHalfHfovRad = 25.0 * M_PI / 180;    // half of each eye's 50-degree hfov
constexpr double kHalfVfovRad = 19.275 * M_PI / 180;  // half of its fovy 38.55 degrees
constexpr double kFovMarginRad = 1.0 * M_PI / 180;

// Deterministic across standard libraries: mt19937_64 is specified bit for bit, and the
// mapping to [0,1) is ours rather than std::uniform_real_distribution's.
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi_inclusive) {
    return lo + static_cast<int>(uniform() * (hi_inclusive - lo + 1));
  }

 private:
  std::mt19937_64 engine_;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string rgbText(const double rgb[3]) {
  return fmt(rgb[0]) + " " + fmt(rgb[1]) + " " + fmt(rgb[2]);
}

void hsvToRgb(double h, double s, double v, double rgb[3]) {
  const double c = v * s, hp = std::fmod(h * 6.0, 6.0),
               x = c * (1 - std::fabs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1) {
    r = c;
    g = x;
  } else if (hp < 2) {
    r = x;
    g = c;
  } else if (hp < 3) {
    g = c;
    b = x;
  } else if (hp < 4) {
    g = x;
    b = c;
  } else if (hp < 5) {
    r = x;
    b = c;
  } else {
    r = c;
    b = x;
  }
  rgb[0] = r + v - c;
  rgb[1] = g + v - c;
  rgb[2] = b + v - c;
}

struct Placed {
  double azimuth, elevation, angular_radius;
};

}  // namespace

std::string generateScene(const SceneGeneratorOptions& o) {
  require(o.objects >= 1 && o.objects <= 64,
          "scene: --objects must be 1..64, got " + std::to_string(o.objects));
  require(o.min_depth_m >= 0.2 && o.max_depth_m <= 10 && o.min_depth_m < o.max_depth_m,
          "scene: depths must satisfy 0.2 <= min < max <= 10 m");
  Random rng(o.seed);
  std::ostringstream assets, bodies;
  static const char* kShapes[] = {"ball", "box", "cylinder", "capsule", "ellipsoid"};
  std::vector<std::array<Placed, 2>> placed;  // per object, as the left and right eye see it
  int index = 0;
  for (int attempt = 0; index < o.objects && attempt < 4000; ++attempt) {
    // Log-uniform depth: near objects as frequent per octave as far ones.
    const double depth =
        o.min_depth_m * std::exp(rng.uniform() * std::log(o.max_depth_m / o.min_depth_m));
    const double az = rng.uniform(-o.max_azimuth_rad, o.max_azimuth_rad);
    const double el = rng.uniform(-o.max_elevation_rad, o.max_elevation_rad);
    const double angular_radius = rng.uniform(0.035, 0.085);
    const bool card = rng.uniform() < o.card_fraction;
    const int shape = rng.integer(0, 4);
    double hue = rng.uniform(), sat = rng.uniform(0.35, 1.0), val = rng.uniform(0.35, 1.0);
    const int texture_kind = rng.integer(0, 2);  // 0 plain, 1 checker, 2 noise
    const double tex_hue = rng.uniform();
    const double yaw = rng.uniform(-M_PI, M_PI);
    const double x = depth, y = depth * std::tan(az),
                 z = kEyeHeight + depth * std::tan(el) / std::cos(az);
    // Objects must not overlap as either eye sees them: near ones shift by up to 11 degrees
    // between the eyes, so the test is made in each eye's own angles.
    Placed candidate[2];
    for (int e = 0; e < 2; ++e) {
      const double ey = e == 0 ? 0.5 * kBaseline : -0.5 * kBaseline;
      const double range = std::hypot(x - kEyeForward, y - ey);
      candidate[e] = {std::atan2(y - ey, x - kEyeForward), std::atan2(z - kEyeHeight, range),
                      angular_radius * depth / range};
    }
    // The Table 2 target must show in both eyes whole: its half-width is 1.5 r (the wide
    // ellipsoid below), and it must lie inside each eye's 50 x 38.6 degree field of view at rest.
    if (o.one_target && index == 0) {
      bool inside = true;
      for (auto& c : candidate) {
        c.angular_radius *= 1.5;
        inside &= std::abs(c.azimuth) + c.angular_radius < kHalfHfovRad - kFovMarginRad &&
                  std::abs(c.elevation) + c.angular_radius < kHalfVfovRad - kFovMarginRad;
      }
      if (!inside) continue;
    }
    bool free = true;
    for (const auto& p : placed)
      for (int e = 0; e < 2; ++e) {
        const double sep = std::hypot(p[e].azimuth - candidate[e].azimuth,
                                      p[e].elevation - candidate[e].elevation);
        if (sep < 1.15 * (p[e].angular_radius + candidate[e].angular_radius)) free = false;
      }
    if (!free) continue;
    placed.push_back({candidate[0], candidate[1]});
    ++index;

    const double r = depth * std::tan(angular_radius);
    const bool target = o.one_target && index == 1;
    const std::string cls = target ? kTargetClass : card ? "card" : kShapes[shape];
    const std::string name = cls + "_" + std::to_string(index);
    double rgb[3], rgb2[3];
    hsvToRgb(hue, sat, val, rgb);
    hsvToRgb(tex_hue, rng.uniform(0.2, 1.0), rng.uniform(0.2, 1.0), rgb2);
    if (target) {
      // One look with a little variation: muted red, like the paper's lips in faces.
      hsvToRgb(0.98 + rng.uniform(-0.02, 0.02), rng.uniform(0.7, 0.9), rng.uniform(0.7, 0.9), rgb);
      bodies << "    <body name=\"" << name << "\" pos=\"" << fmt(x) << " " << fmt(y) << " "
             << fmt(z) << "\" euler=\"0 0 " << fmt(std::atan2(y, x - kEyeForward)) << "\">\n"
             << "      <geom type=\"ellipsoid\" size=\"" << fmt(r * 0.5) << " " << fmt(r * 1.5)
             << " " << fmt(r * 0.65) << "\" rgba=\"" << rgbText(rgb) << " 1\"/>\n    </body>\n";
      continue;
    }
    std::string material_attr = " rgba=\"" + rgbText(rgb) + " 1\"";
    if (texture_kind != 0 || card) {
      // Cards are textured two times out of three: texture lets a landmark be localised finely.
      const bool noise = texture_kind == 2 || (card && texture_kind == 0 && rng.uniform() < 0.5);
      assets << "    <texture name=\"tex_" << name << "\" type=\"cube\" builtin=\""
             << (noise ? "flat" : "checker") << "\" rgb1=\"" << rgbText(rgb) << "\" rgb2=\""
             << rgbText(rgb2) << "\" width=\"64\" height=\"64\"";
      if (noise)
        assets << " mark=\"random\" random=\"" << fmt(rng.uniform(0.15, 0.4)) << "\" markrgb=\""
               << rgbText(rgb2) << "\"";
      assets << "/>\n";
      assets << "    <material name=\"mat_" << name << "\" texture=\"tex_" << name
             << "\" texrepeat=\"1 1\" specular=\"0.2\"/>\n";
      material_attr = " material=\"mat_" + name + "\"";
    }
    bodies << "    <body name=\"" << name << "\" pos=\"" << fmt(x) << " " << fmt(y) << " " << fmt(z)
           << "\"";
    if (card) {
      // Frontoparallel: the card's face normal points back at the head's eyes.
      bodies << " euler=\"0 0 " << fmt(std::atan2(y, x - kEyeForward)) << "\">\n";
      bodies << "      <geom type=\"box\" size=\"0.004 " << fmt(r) << " " << fmt(r * 0.75) << "\""
             << material_attr << "/>\n";
    } else {
      bodies << " euler=\"0 0 " << fmt(yaw) << "\">\n";
      switch (shape) {
        case 0:
          bodies << "      <geom type=\"sphere\" size=\"" << fmt(r) << "\"";
          break;
        case 1:
          bodies << "      <geom type=\"box\" size=\"" << fmt(r * 0.7) << " " << fmt(r * 0.6) << " "
                 << fmt(r * 0.75) << "\"";
          break;
        case 2:
          bodies << "      <geom type=\"cylinder\" size=\"" << fmt(r * 0.6) << " " << fmt(r * 0.85)
                 << "\"";
          break;
        case 3:
          bodies << "      <geom type=\"capsule\" size=\"" << fmt(r * 0.45) << " " << fmt(r * 0.5)
                 << "\"";
          break;
        default:
          bodies << "      <geom type=\"ellipsoid\" size=\"" << fmt(r * 0.9) << " " << fmt(r * 0.6)
                 << " " << fmt(r * 0.75) << "\"";
      }
      bodies << material_attr << "/>\n";
    }
    bodies << "    </body>\n";
  }
  require(index == o.objects, "scene: cannot place " + std::to_string(o.objects) +
                                  " objects without overlap in the field of view (placed " +
                                  std::to_string(index) + ")");

  std::string floor_colours = "rgb1=\"0.42 0.40 0.38\" rgb2=\"0.36 0.34 0.33\"";
  std::string wall_texture =
      "builtin=\"flat\" rgb1=\"0.62 0.60 0.56\" width=\"64\" height=\"64\" mark=\"random\" "
      "random=\"0.05\" markrgb=\"0.5 0.5 0.5\"";
  std::string wall_repeat = "4 4";
  double wall_half_height = 1.5;
  std::ostringstream fixtures;
  if (o.busy_background) {
    Random bg(o.seed ^ 0x9e3779b97f4a7c15ull);
    auto colour = [&bg](double s_lo, double s_hi, double v_lo, double v_hi) {
      double rgb[3];
      hsvToRgb(bg.uniform(), bg.uniform(s_lo, s_hi), bg.uniform(v_lo, v_hi), rgb);
      return rgbText(rgb);
    };
    floor_colours =
        "rgb1=\"" + colour(0.1, 0.5, 0.35, 0.7) + "\" rgb2=\"" + colour(0.1, 0.5, 0.2, 0.5) + "\"";
    // Speckled (random marks), like stucco or foliage: texture without symmetric tiles.
    wall_texture = "builtin=\"flat\" rgb1=\"" + colour(0.1, 0.6, 0.4, 0.8) + "\" markrgb=\"" +
                   colour(0.1, 0.6, 0.2, 0.6) + "\" mark=\"random\" random=\"" +
                   fmt(bg.uniform(0.2, 0.5)) + "\" width=\"128\" height=\"128\"";
    wall_repeat = fmt(bg.uniform(2, 6)) + " " + fmt(bg.uniform(1, 3));
    wall_half_height = 0.5 * bg.uniform(1.4, 2.3);  // the wall's top at 1.4-2.3 m: sky above it
    const double wall_x = o.max_depth_m + 1.5;
    const int pillars = bg.integer(1, 2);
    for (int k = 0; k < pillars; ++k) {
      const double h = bg.uniform(1.0, 2.6);
      fixtures << "    <geom name=\"pillar_" << k << "\" type=\"box\" pos=\""
               << fmt(wall_x - bg.uniform(0.3, 1.2)) << " " << fmt(bg.uniform(-2.0, 2.0)) << " "
               << fmt(0.5 * h) << "\" size=\"0.08 0.08 " << fmt(0.5 * h) << "\" rgba=\""
               << colour(0.0, 0.4, 0.3, 0.9) << " 1\"/>\n";
    }
  }

  const std::string wall_half_height_text = o.busy_background ? fmt(wall_half_height) : "1.5";
  std::ostringstream xml;
  xml << "<!-- Generated by `smart scene --seed " << o.seed << " --objects " << o.objects
      << "`: do not edit; regenerate. -->\n"
      << "<mujoco model=\"generated_" << o.seed << "\">\n"
      << "  <include file=\"" << o.head_include << "\"/>\n"
      << "  <asset>\n"
      << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.9\" "
         "rgb2=\"0.15 0.2 0.35\" width=\"256\" height=\"256\"/>\n"
      << "    <texture name=\"floor_tex\" type=\"2d\" builtin=\"checker\" " << floor_colours
      << " width=\"256\" height=\"256\"/>\n"
      << "    <material name=\"floor_mat\" texture=\"floor_tex\" texrepeat=\"8 8\"/>\n"
      << "    <texture name=\"wall_tex\" type=\"2d\" " << wall_texture << "/>\n"
      << "    <material name=\"wall_mat\" texture=\"wall_tex\" texrepeat=\"" << wall_repeat
      << "\"/>\n"
      << assets.str() << "  </asset>\n"
      << "  <worldbody>\n"
      << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 5\" dir=\"0.3 0.2 -1\" "
         "diffuse=\"0.6 0.6 0.6\" castshadow=\"false\"/>\n"
      << "    <geom name=\"floor\" type=\"plane\" size=\"8 8 0.1\" material=\"floor_mat\"/>\n"
      // MuJoCo maps a 2D texture onto a box by its local x and y: the wall's face must lie in its
      // local xy plane (facing the head along local z), or the marks smear into vertical stripes.
      << "    <geom name=\"back_wall\" type=\"box\" pos=\"" << fmt(o.max_depth_m + 1.5) << " 0 "
      << wall_half_height_text << "\" size=\"6 " << wall_half_height_text
      << " 0.05\" xyaxes=\"0 1 0 0 0 1\" material=\"wall_mat\"/>\n"
      << fixtures.str() << bodies.str() << "  </worldbody>\n"
      << "</mujoco>\n";
  return xml.str();
}

std::string headIncludePathFor(const std::filesystem::path& scene_file,
                               const std::filesystem::path& head_model_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::absolute(scene_file, ec).parent_path();
  const fs::path model = fs::weakly_canonical(fs::absolute(head_model_file, ec), ec);
  // MuJoCo 2.2 prefixes every include with the main file's folder, even an absolute path:
  // the include must be relative.
  const fs::path rel = fs::relative(model, fs::weakly_canonical(dir, ec), ec);
  require(!ec && !rel.empty(), "scene: cannot express " + model.string() + " relative to " +
                                   dir.string() + " for <include>");
  return rel.generic_string();
}

}  // namespace smart
