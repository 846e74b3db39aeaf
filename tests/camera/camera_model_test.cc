#include "camera/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "camera/test_lenses.h"
#include "core/error.h"

namespace smart {
namespace {

using camera_test::nominalEye;

constexpr double kDeg = M_PI / 180.0;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const SmartError& e) {
    return e.what();
  }
  return "";
}

TEST(CameraModel, PresetsHaveTheDocumentedValues) {
  const CameraModelParams ideal = cameraPreset("ideal");
  EXPECT_EQ(ideal.preset, "ideal");
  EXPECT_EQ(ideal.k1, 0);
  EXPECT_EQ(ideal.read_noise_sigma, 0);
  EXPECT_EQ(ideal.latency_frames, 0);
  const CameraModelParams typical = cameraPreset("typical");
  EXPECT_EQ(typical.k1, -0.25);
  EXPECT_EQ(typical.k2, 0.06);
  EXPECT_EQ(typical.vignetting, 0.25);
  EXPECT_EQ(typical.latency_frames, 1);
  EXPECT_EQ(typical.exposure_time_s, 0.010);
  const CameraModelParams harsh = cameraPreset("harsh");
  EXPECT_EQ(harsh.k1, -0.45);
  EXPECT_EQ(harsh.k2, 0.15);
  EXPECT_EQ(harsh.read_noise_sigma, 4);
  EXPECT_EQ(harsh.latency_frames, 2);
  EXPECT_EQ(harsh.vertical_misalignment_max_deg, 0.4);
  for (const char* name : {"ideal", "typical", "harsh"}) {
    EXPECT_NO_THROW(validate(cameraPreset(name), name));
  }
}

TEST(CameraModel, UnknownPresetThrowsListingTheNames) {
  const std::string e = errorOf([] { cameraPreset("bogus"); });
  EXPECT_NE(e.find("bogus"), std::string::npos) << e;
  EXPECT_NE(e.find("ideal, typical, harsh"), std::string::npos) << e;
}

TEST(CameraModel, IdealGivesTheNominalCameraExactly) {
  const PinholeCamera nominal = nominalEye();
  for (uint64_t seed : {1ull, 2ull, 12345ull}) {
    CameraModelParams p = cameraPreset("ideal");
    p.seed = seed;
    const CameraPairTruth t = drawCameraPair(p, nominal);
    for (const EyeCameraTruth& e : t.eye) {
      EXPECT_EQ(e.lens.pinhole.fx, nominal.fx);
      EXPECT_EQ(e.lens.pinhole.fy, nominal.fy);
      EXPECT_EQ(e.lens.pinhole.cx, nominal.cx);
      EXPECT_EQ(e.lens.pinhole.cy, nominal.cy);
      EXPECT_EQ(e.lens.pinhole.width, nominal.width);
      EXPECT_TRUE(e.lens.distortion.isZero());
      EXPECT_TRUE(SensorModel(e.sensor, {320, 240}, 1).isIdentity());
      EXPECT_EQ(e.zero_offset_rad, 0);
      EXPECT_EQ(e.pitch_offset_rad, 0);
    }
    EXPECT_EQ(t.latency_frames, 0);
    EXPECT_EQ(t.exposure_time_s, 0);
  }
}

TEST(CameraModel, DrawIsDeterministicInSeed) {
  CameraModelParams p = cameraPreset("typical");
  p.seed = 77;
  const nlohmann::json a = toJson(drawCameraPair(p, nominalEye()));
  const nlohmann::json b = toJson(drawCameraPair(p, nominalEye()));
  EXPECT_EQ(a, b);
  p.seed = 78;
  const nlohmann::json c = toJson(drawCameraPair(p, nominalEye()));
  EXPECT_NE(a["left"]["intrinsics_continuous"]["fx"], c["left"]["intrinsics_continuous"]["fx"]);
  // The eyes differ from each other.
  EXPECT_NE(a["left"]["distortion"]["k1"], a["right"]["distortion"]["k1"]);
}

TEST(CameraModel, DrawDoesNotDependOnTheStandardLibrary) {
  // splitmix64 from seed 1, mapped to [0, 1) by its top 53 bits: these are the first draws of
  // the typical preset (the brighter eye, then the left eye's fx), pinned so that a change to
  // the generator or the order of the draws shows.
  CameraModelParams p = cameraPreset("typical");
  p.seed = 1;
  const CameraPairTruth t = drawCameraPair(p, nominalEye());
  const uint64_t first = 0x910A2DEC89025CC1ull, second = 0xBEEB8DA1658EEC67ull;
  const double u1 = double(first >> 11) * 0x1.0p-53, u2 = double(second >> 11) * 0x1.0p-53;
  EXPECT_EQ(t.eye[0].sensor.exposure_gain, u1 < 0.5 ? 1.05 : 0.95);
  EXPECT_DOUBLE_EQ(t.eye[0].lens.pinhole.fx, nominalEye().fx * (1 + 0.02 * (2 * u2 - 1)));
}

TEST(CameraModel, DrawsStayWithinThePresetsBounds) {
  const PinholeCamera nominal = nominalEye();
  for (const char* name : {"typical", "harsh"}) {
    CameraModelParams p = cameraPreset(name);
    bool left_brighter = false, right_brighter = false;
    for (uint64_t seed = 1; seed <= 200; ++seed) {
      p.seed = seed;
      CameraPairTruth t;
      ASSERT_NO_THROW(t = drawCameraPair(p, nominal)) << name << " seed " << seed;
      EXPECT_EQ(t.latency_frames, p.latency_frames);
      EXPECT_EQ(t.exposure_time_s, p.exposure_time_s);
      EXPECT_EQ(t.preset, name);
      EXPECT_NEAR(
          t.eye[0].sensor.exposure_gain - t.eye[1].sensor.exposure_gain,
          t.eye[0].sensor.exposure_gain > 1 ? p.exposure_difference : -p.exposure_difference,
          1e-12);
      (t.eye[0].sensor.exposure_gain > 1 ? left_brighter : right_brighter) = true;
      for (const EyeCameraTruth& e : t.eye) {
        const PinholeCamera& c = e.lens.pinhole;
        const LensDistortion& d = e.lens.distortion;
        EXPECT_LE(std::abs(c.fx / nominal.fx - 1), p.focal_error);
        EXPECT_LE(std::abs(c.fy / nominal.fy - 1), p.focal_error);
        EXPECT_LE(std::abs(c.cx - nominal.cx), p.principal_offset_px);
        EXPECT_LE(std::abs(c.cy - nominal.cy), p.principal_offset_px);
        EXPECT_LE(std::abs(d.k1 / p.k1 - 1), p.distortion_spread + 1e-12);
        EXPECT_LE(std::abs(d.k2 / p.k2 - 1), p.distortion_spread + 1e-12);
        EXPECT_EQ(d.k3, 0);
        EXPECT_GE(d.p1, 0);
        EXPECT_LE(d.p1, 2 * p.p1);
        EXPECT_LE(d.p2, 2 * p.p2);
        EXPECT_EQ(e.sensor.read_noise_sigma, p.read_noise_sigma);
        EXPECT_EQ(e.sensor.vignetting, p.vignetting);
        for (double wb : e.sensor.white_balance_bgr) {
          EXPECT_LE(std::abs(wb - 1), 0.5 * p.white_balance_difference);
        }
        EXPECT_LE(std::abs(e.zero_offset_rad), p.zero_offset_max_deg * kDeg + 1e-15);
        EXPECT_LE(std::abs(e.pitch_offset_rad),
                  0.5 * p.vertical_misalignment_max_deg * kDeg + 1e-15);
      }
    }
    EXPECT_TRUE(left_brighter && right_brighter) << name;
  }
}

TEST(CameraModel, ValidateRefusesBadValuesNamingTheField) {
  auto message = [](auto edit) {
    CameraModelParams p = cameraPreset("typical");
    edit(p);
    return errorOf([&] { validate(p, "cam.json"); });
  };
  EXPECT_EQ(message([](CameraModelParams&) {}), "");
  EXPECT_EQ(message([](CameraModelParams& p) {
              p.read_noise_sigma = -1;
            }).rfind("cam.json: camera.read_noise_sigma must be >= 0", 0),
            0u);
  EXPECT_NE(message([](CameraModelParams& p) { p.vignetting = 1; }).find("camera.vignetting"),
            std::string::npos);
  EXPECT_NE(
      message([](CameraModelParams& p) { p.latency_frames = -1; }).find("camera.latency_frames"),
      std::string::npos);
  EXPECT_NE(message([](CameraModelParams& p) {
              p.shot_noise_gain = -0.1;
            }).find("camera.shot_noise_gain"),
            std::string::npos);
  EXPECT_NE(message([](CameraModelParams& p) { p.focal_error = NAN; }).find("camera.focal_error"),
            std::string::npos);
}

TEST(CameraModel, DrawRefusesAFoldingLensNamingTheEye) {
  CameraModelParams p = cameraPreset("typical");
  p.k1 = -0.6;
  p.k2 = 0;
  const std::string e = errorOf([&] { drawCameraPair(p, nominalEye()); });
  EXPECT_EQ(e.rfind("camera.left.k1: ", 0), 0u) << e;
}

TEST(CameraModel, HarshDoesNotFoldAtFiftyDegrees) {
  // 320x240, 50 degrees horizontal (fx 343 px): 500 draws of the harsh preset pass
  // requireUnfolded (drawCameraPair calls it per eye).
  CameraModelParams p = cameraPreset("harsh");
  for (uint64_t seed = 1000; seed < 1500; ++seed) {
    p.seed = seed;
    ASSERT_NO_THROW(drawCameraPair(p, nominalEye())) << seed;
  }
}

TEST(CameraModel, EyeNoiseSeedsDifferPerEyeAndSeed) {
  EXPECT_NE(eyeNoiseSeed(1, 0), eyeNoiseSeed(1, 1));
  EXPECT_NE(eyeNoiseSeed(1, 0), eyeNoiseSeed(2, 0));
  EXPECT_EQ(eyeNoiseSeed(5, 1), eyeNoiseSeed(5, 1));
  EXPECT_THROW(eyeNoiseSeed(1, 2), SmartError);
}

TEST(CameraModel, TruthJsonHasEveryParameter) {
  CameraModelParams p = cameraPreset("harsh");
  p.seed = 5;
  const CameraPairTruth t = drawCameraPair(p, nominalEye());
  const nlohmann::json j = toJson(t);
  EXPECT_EQ(j["preset"], "harsh");
  EXPECT_EQ(j["seed"], 5u);
  EXPECT_EQ(j["latency_frames"], 2);
  EXPECT_EQ(j["exposure_time_s"], 0.020);
  for (const char* eye : {"left", "right"}) {
    const nlohmann::json& e = j[eye];
    const int i = std::string(eye) == "left" ? 0 : 1;
    EXPECT_EQ(e["intrinsics_continuous"]["cx"], t.eye[i].lens.pinhole.cx);
    EXPECT_EQ(e["intrinsics_opencv"]["cx"], t.eye[i].lens.pinhole.cx - 0.5);
    EXPECT_EQ(e["intrinsics_opencv"]["K"][1][2], t.eye[i].lens.pinhole.cy - 0.5);
    EXPECT_EQ(e["intrinsics_opencv"]["D_k1_k2_p1_p2_k3"][2], t.eye[i].lens.distortion.p1);
    EXPECT_TRUE(e["intrinsics_continuous"].contains("convention"));
    EXPECT_TRUE(e["intrinsics_opencv"].contains("convention"));
    for (const char* k : {"k1", "k2", "k3", "p1", "p2"}) EXPECT_TRUE(e["distortion"].contains(k));
    EXPECT_EQ(e["sensor"]["exposure_gain"], t.eye[i].sensor.exposure_gain);
    EXPECT_EQ(e["sensor"]["white_balance_bgr"].size(), 3u);
    EXPECT_NEAR(e["zero_offset_deg"].get<double>(), t.eye[i].zero_offset_rad / kDeg, 1e-12);
    EXPECT_NEAR(e["pitch_offset_deg"].get<double>(), t.eye[i].pitch_offset_rad / kDeg, 1e-12);
  }
}

}  // namespace
}  // namespace smart
