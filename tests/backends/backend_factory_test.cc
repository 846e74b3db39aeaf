// makeBackend: the simulated head comes with its kinematics, ground truth and world; options
// that name no backend, or lack the scene or port a backend needs, end in a SmartError saying so.
#include "backends/backend_factory.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/mujoco_head.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

void expectError(const BackendOptions& o, const std::string& part) {
  try {
    makeBackend(o);
    FAIL() << "no SmartError, expected one with \"" << part << "\"";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(BackendFactory, SimBackendHasKinematicsGroundTruthAndWorld) {
  const std::filesystem::path dir = test::makeTempDir("backend-factory-test");
  BackendOptions o;
  o.scene = test::writeSceneWithHead(
                dir, "card.xml",
                "<body name='card_1' pos='1.5 0 1.2'><geom type='box' size='0.01 0.5 0.5'/></body>")
                .string();
  o.baseline = 0.1;
  const Backend b = makeBackend(o);
  ASSERT_NE(b.head, nullptr);
  EXPECT_EQ(b.head->name(), "sim");
  ASSERT_NE(b.truth, nullptr);
  ASSERT_NE(b.world, nullptr);
  EXPECT_NEAR(b.kinematics.baseline(), 0.1, 1e-9);
  EXPECT_NEAR(b.world->baseline(), 0.1, 1e-9);
  EXPECT_EQ(b.truth->objectOnAxis(Eye::Left), "card_1");
  std::filesystem::remove_all(dir);
}

TEST(BackendFactory, MissingPiecesAreNamed) {
  BackendOptions o;
  o.backend = "robot";
  expectError(o, "unknown backend 'robot'");
  o.backend = "sim";
  expectError(o, "--scene");
  o.backend = "serial";
  expectError(o, "--port");
  o.port = "/dev/null/no-such-port";
  o.cameras = "sim";
  expectError(o, "--cameras sim needs --scene");
}

}  // namespace
}  // namespace smart
