// Test support for the controller's units that look at images: both eyes of the real head model
// verged on the middle of a textured card 1 m straight ahead (70 px wide), a speckled wall 2.2 m
// behind it.
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>

#include "sim/sim_head.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart::test {

struct VergedCard {
  VergedCard() {
    dir = makeTempDir("verged-card");
    const auto scene = writeSceneWithHead(
        dir, "card.xml",
        "<light pos=\"0.5 0 3\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\"/>"
        "<geom name=\"back_wall\" type=\"box\" pos=\"3.2 0 1.2\" size=\"4 2 0.05\" "
        "xyaxes=\"0 1 0 0 0 1\" material=\"wall_mat\"/>"
        "<body name=\"card_a\" pos=\"1.0 0 1.2\"><geom type=\"box\" size=\"0.003 0.1 0.1\" "
        "material=\"card_mat\"/></body>",
        // Marks the camera resolves (24 texels across the card's 70 px), a speckled wall.
        "<texture name=\"card_tex\" type=\"cube\" builtin=\"flat\" rgb1=\"0.2 0.5 0.9\" "
        "width=\"24\" height=\"24\" mark=\"random\" random=\"0.3\" markrgb=\"0.95 0.95 0.95\"/>"
        "<material name=\"card_mat\" texture=\"card_tex\"/>"
        "<texture name=\"wall_tex\" type=\"2d\" builtin=\"flat\" rgb1=\"0.7 0.72 0.75\" "
        "width=\"64\" height=\"64\" mark=\"random\" random=\"0.04\" markrgb=\"0.6 0.62 0.65\"/>"
        "<material name=\"wall_mat\" texture=\"wall_tex\" texrepeat=\"6 6\"/>");
    head = std::make_unique<SimHead>(SimHeadOptions{.scene = scene});
    // Eyes 1.2 m high at y = +-0.06: each turns inwards onto the card's middle, 1 m ahead of the
    // tilt axis' eyes (HeadGeometry: eye pan axes 0.03 m ahead of it).
    const double pan = std::atan(0.06 / (1.0 - 0.03));
    head->setPose(JointVector(0, 0, -pan, pan));
    head->grab(frame);
    color = {frame.left.color, frame.right.color};
  }
  ~VergedCard() { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
  std::unique_ptr<SimHead> head;
  StereoFrame frame;
  std::array<cv::Mat, 2> color;
};

}  // namespace smart::test
