// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../config/fake_plugin_schemas.h"
#include "framework/config/config_loader.h"
#include "framework/config/param_conversion.h"
#include "framework/config/source_file.h"

namespace avm::rig {
namespace {

using config::testing::FakePluginSchemas;
using config::testing::problems_of;
using ::testing::ElementsAre;

const std::string kDir = std::string(AVM_TEST_DATA_DIR) + "/rig";

std::string fixture(const std::string& name) { return kDir + "/" + name; }

std::vector<std::string> load_problems(const std::string& name,
                                       const std::vector<std::string>& overrides = {}) {
  const FakePluginSchemas schemas;
  std::vector<config::Override> parsed;
  std::vector<config::Problem> ignored;
  for (size_t i = 0; i < overrides.size(); ++i) {
    parsed.push_back(*config::parse_override(overrides[i], &ignored, i));
  }
  return problems_of([&] { load_rig(fixture(name), parsed, &schemas); });
}

std::vector<std::string> lines(const std::vector<config::Problem>& problems) {
  std::vector<std::string> out;
  out.reserve(problems.size());
  for (const auto& p : problems) {
    out.push_back(p.to_string());
  }
  return out;
}

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12) << a.transpose() << " vs " << b.transpose();
}

TEST(RigLoader, FileWithThreeMistakesGivesExactlyThreeMessages) {
  const std::string f = fixture("three_mistakes.yaml");
  EXPECT_THAT(load_problems("three_mistakes.yaml"),
              ElementsAre(f +
                              ":9:11: cameras.front.name: duplicate name \"front\" (also given "
                              "at " +
                              f + ":4:11)",
                          f + ":14:20: cameras.front.time_offset_s: expected double in [-1, 1] "
                              "[s], got 2.5",
                          f + ":16:12: wheels.radii_m: expected double array 1x4 in [0.05, 5] "
                              "[m], got [0.31, -0.31, 0.3, 0.3]"));
}

TEST(RigLoader, PosesMustBeRigidAndGivenOneWay) {
  const std::string f = fixture("poses.yaml");
  EXPECT_THAT(
      load_problems("poses.yaml"),
      ElementsAre(f + ":8:15: cameras.skewed.T_base_cam.matrix: expected a rigid transform: "
                      "rotation is not orthonormal (max |R^T R - I| = 0.1 > 1e-06)",
                  f + ":13:26: cameras.mirrored.T_base_cam.matrix: expected a rigid transform: "
                      "rotation has determinant -1 (a reflection, not a rotation)",
                  f + ":18:17: cameras.both.T_base_cam: expected either {translation, rpy_deg} "
                      "or {matrix}, not both",
                  f + ":23:31: cameras.short.T_base_cam.translation: expected double array 1x3 "
                      "[m], got 1x2",
                  f + ":23:55: cameras.short.T_base_cam.rpy_deg[2]: expected double, got \"90\"",
                  f + ":25:24: imu.T_base_imu.matrix: expected a rigid transform: bottom row "
                      "must be [0, 0, 0, 1], got [0, 0, 1, 1]",
                  f + ":27:17: bev.base_link_px: expected a pixel inside the 1354x1632 BEV "
                      "image, got [676.5, 2000]"));
}

TEST(RigLoader, CameraModelsAndTheirParametersAreChecked) {
  const std::string f = fixture("models.yaml");
  EXPECT_THAT(
      load_problems("models.yaml"),
      ElementsAre(f + ":4:12: cameras.front.model: unknown camera_model plugin \"kanala_brandt\"; "
                      "did you mean \"kannala_brandt\"? available: kannala_brandt, pinhole",
                  f + ":10:18: cameras.left.params.fx: expected double in [1, 100000] [px], got "
                      "\"abc\"",
                  f + ":10:23: cameras.left.params.fxx: unknown parameter \"fxx\" of "
                      "camera_model plugin \"pinhole\"; did you mean \"fx\"?",
                  f + ":10:38: cameras.left.params.width: 1280 differs from the camera's width "
                      "640; give the image size once, as the camera's width and height",
                  f + ":10:63: cameras.left.params.max_incidence_deg: expected double in [1, 89] "
                      "[deg], got 95",
                  f + ":14:5: cameras[2].height: missing; expected integer in [1, 16384] [px]",
                  f + ":14:11: cameras[2].name: expected letters, digits and '_' (it names the "
                      "frame <name>_optical), got \"left cam\"",
                  f + ":15:12: cameras[2].model: expected a camera_model plugin name, got \"\"",
                  f + ":16:12: cameras[2].width: expected integer in [1, 16384] [px], got 0"));
}

TEST(RigLoader, StructureProblemsAreReported) {
  const std::string f = fixture("structure.yaml");
  EXPECT_THAT(
      load_problems("structure.yaml"),
      ElementsAre(f + ":1:1: rig_version: missing; expected integer in [1, 1]",
                  f + ":2:10: cameras: expected at least 1 item, got 0",
                  f + ":3:47: bev.resolution: unknown key \"resolution\"; expected one of: "
                      "width_px, height_px, metres_per_pixel, base_link_px",
                  f + ":5:3: wheels.ticks_per_revolution: missing; expected integer in "
                      "[1, 1000000]",
                  f + ":5:3: wheels.front_track_m: missing; expected double in [0.1, 5] [m]",
                  f + ":5:3: wheels.rear_track_m: missing; expected double in [0.1, 5] [m]",
                  f + ":5:3: wheels.wheelbase_m: missing; expected double in [0.1, 10] [m]",
                  f + ":5:12: wheels.radii_m: expected double array 1x4 in [0.05, 5] [m], got "
                      "1x2",
                  f + ":6:1: extra: unknown key \"extra\"; expected one of: rig_version, name, "
                      "cameras, bev, imu, wheels, T_base_vehicle"));
}

TEST(RigLoader, SyntaxErrorHasItsLocation) {
  EXPECT_THAT(load_problems("syntax_error.yaml"),
              ElementsAre(fixture("syntax_error.yaml") +
                          ":4:4: YAML syntax error: end of sequence not found"));
}

TEST(RigLoader, UnknownCameraModelsCanBeAccepted) {
  FakePluginSchemas schemas;
  schemas.remove(AVM_FAMILY_CAMERA_MODEL, "kannala_brandt");
  const std::string f = config::kBuiltinPrefix + std::string("/configs/rigs/sim_garage.yaml");
  const auto strict = problems_of([&] { load_rig(f, {}, &schemas); });
  ASSERT_EQ(strict.size(), 4u);
  EXPECT_EQ(strict[0], f + ":15:12: cameras.front.model: unknown camera_model plugin "
                           "\"kannala_brandt\"; available: pinhole");
  RigLoadOptions lenient;
  lenient.accept_unknown_camera_models = true;
  const LoadedRig rig = load_rig(f, {}, &schemas, lenient);
  ASSERT_EQ(rig.warnings.size(), 4u);
  EXPECT_EQ(lines(rig.warnings)[3],
            f + ":36:12: cameras.right.model: unknown camera_model plugin \"kannala_brandt\"; "
                "available: pinhole; its parameters are not checked");
  // Inferred types: the parameters travel as written, without width and height added.
  EXPECT_EQ(rig.rig.cameras[0].params.size(), 8u);
  EXPECT_EQ(rig.rig.cameras[0].params.value(0).as_double(), 330.0);
}

TEST(RigLoader, ReadsEveryKeyIntoTheRig) {
  const FakePluginSchemas schemas;
  const LoadedRig loaded = load_rig(fixture("good.yaml"), {}, &schemas);
  EXPECT_TRUE(loaded.warnings.empty());
  const Rig& rig = loaded.rig;
  EXPECT_EQ(rig.name, "test_car");
  ASSERT_EQ(rig.cameras.size(), 2u);
  const Camera& front = rig.cameras[0];
  EXPECT_EQ(front.model, "pinhole");
  EXPECT_EQ(front.width, 640);
  EXPECT_EQ(front.time_offset_s, 0.01);
  EXPECT_EQ(front.location.line, 5);
  // The model's parameters: typed by its schema, defaults filled, the image size from the rig.
  ASSERT_EQ(front.params.size(), 12u);
  EXPECT_EQ(front.params.value(0).type(), AVM_PARAM_DOUBLE);
  EXPECT_EQ(front.params.value(0).as_double(), 400.0);
  EXPECT_EQ(front.params.name(9), "width");
  EXPECT_EQ(front.params.value(9).as_int(), 640);
  EXPECT_EQ(front.params.value(10).as_int(), 480);
  EXPECT_EQ(front.params.value(11).as_double(), 80.0);
  expect_near(front.T_base_cam.translation(), {3.7, 0.0, 0.8});
  // Pitched down 35 degrees, looking forward.
  expect_near(front.T_base_cam.linear().col(2),
              {std::cos(35.0 * M_PI / 180), 0.0, -std::sin(35.0 * M_PI / 180)});
  const Camera& rear = rig.cameras[1];
  expect_near(rear.T_base_cam.translation(), {-1.0, 0.0, 0.9});
  expect_near(rear.T_base_cam.linear().col(0), {0.0, -1.0, 0.0});
  EXPECT_EQ(rig.bev.base_link_px, Eigen::Vector2d(676.5, 948.5));
  EXPECT_EQ(rig.bev.metres_per_pixel, 0.010524);
  ASSERT_TRUE(rig.imu);
  expect_near(rig.imu->T_base_imu.translation(), {1.4, 0.0, 0.5});
  EXPECT_TRUE(rig.imu->T_base_imu.linear().isIdentity());
  ASSERT_TRUE(rig.wheels);
  EXPECT_EQ(rig.wheels->radii_m, (std::array<double, 4>{0.31, 0.31, 0.3, 0.3}));
  EXPECT_EQ(rig.wheels->ticks_per_revolution, 96);
  EXPECT_EQ(rig.wheels->rear_track_m, 1.55);
  EXPECT_EQ(rig.wheels->time_offset_s, -0.005);
  ASSERT_TRUE(rig.T_base_vehicle);
  expect_near(rig.T_base_vehicle->translation(), {1.4, 0.0, 0.0});
}

TEST(RigLoader, OptionalPartsStayAbsentAndBaseLinkDefaultsToTheCentre) {
  const LoadedRig loaded = load_rig_text(
      "rig_version: 1\ncameras: [{name: c, model: m, width: 8, height: 6, T_base_cam: {}}]\n"
      "bev: {width_px: 101, height_px: 51}\n",
      "r.yaml", {}, nullptr);
  EXPECT_FALSE(loaded.rig.imu);
  EXPECT_FALSE(loaded.rig.wheels);
  EXPECT_FALSE(loaded.rig.T_base_vehicle);
  EXPECT_EQ(loaded.rig.bev.base_link_px, Eigen::Vector2d(50.0, 25.0));
  EXPECT_TRUE(loaded.rig.cameras[0].T_base_cam.matrix().isIdentity());
}

TEST(RigLoader, OverridesChangeSingleKeysAndTheirErrorsNameThem) {
  const FakePluginSchemas schemas;
  std::vector<config::Problem> problems;
  std::vector<config::Override> ok = {
      *config::parse_override("cameras.front.params.fx=401", &problems, 0),
      *config::parse_override("bev.base_link_px=[600, 900]", &problems, 1)};
  const LoadedRig rig = load_rig(fixture("good.yaml"), ok, &schemas);
  EXPECT_EQ(rig.rig.cameras[0].params.value(0).as_double(), 401.0);
  EXPECT_EQ(rig.rig.bev.base_link_px, Eigen::Vector2d(600, 900));
  EXPECT_THAT(load_problems("good.yaml", {"cameras.front.params.fx=abc", "cameras.side.width=3",
                                          "cameras.rear.widht=3"}),
              ElementsAre("--set cameras.front.params.fx=abc: expected double in [1, 100000] "
                          "[px], got \"abc\"",
                          "--set cameras.side.width=3: no item \"side\" in cameras (items: front, "
                          "rear)",
                          "--set cameras.rear.widht=3: unknown key \"widht\"; did you mean "
                          "\"width\"?"));
}

TEST(RigLoader, OverridesFromTheConfigurationNameTheirOrigin) {
  const FakePluginSchemas schemas;
  const std::string text =
      "config_version: 1\nrig:\n  file: " + fixture("good.yaml") +
      "\n  overrides:\n    cameras.front.params.fx: abc\n    cameras.side.width: 3\n";
  const config::LoadedConfig c =
      config::load_config_text(text, "x.yaml", {"rig.overrides.cameras.rear.width=0"}, &schemas);
  EXPECT_THAT(problems_of([&] { load_rig(c.config.rig.file, c.config.rig.overrides, &schemas); }),
              ElementsAre("x.yaml:5:30: cameras.front.params.fx: expected double in [1, 100000] "
                          "[px], got \"abc\"",
                          "x.yaml:6:5: cameras.side.width: no item \"side\" in cameras (items: "
                          "front, rear)",
                          "--set rig.overrides.cameras.rear.width=0: expected integer in "
                          "[1, 16384] [px], got 0"));
}

TEST(RigLoader, PrintedRigReadsBackToTheSameBytesAndRig) {
  const FakePluginSchemas schemas;
  const LoadedRig first = load_rig(fixture("good.yaml"), {}, &schemas);
  const std::string printed = print_rig(first);
  std::string dir_pattern = (std::filesystem::temp_directory_path() / "avm_rig_XXXXXX").string();
  const std::string dir = mkdtemp(dir_pattern.data());
  const std::string path = dir + "/rig.yaml";
  std::ofstream(path) << printed;
  const LoadedRig second = load_rig(path, {}, &schemas);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(print_rig(second), printed);
  ASSERT_EQ(second.rig.cameras.size(), first.rig.cameras.size());
  for (size_t i = 0; i < first.rig.cameras.size(); ++i) {
    const Camera& a = first.rig.cameras[i];
    const Camera& b = second.rig.cameras[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_TRUE(config::same_params(a.params, b.params));
    EXPECT_TRUE(a.T_base_cam.matrix() == b.T_base_cam.matrix());
  }
  EXPECT_TRUE(first.rig.bev == second.rig.bev);
  EXPECT_TRUE(first.rig.T_base_vehicle->matrix() == second.rig.T_base_vehicle->matrix());
}

TEST(RigLoader, TheSimulatedGarageRigIsATypicalCar) {
  const FakePluginSchemas schemas;  // knows kannala_brandt
  const LoadedRig loaded = load_rig("<built-in>/configs/rigs/sim_garage.yaml", {}, &schemas);
  const Rig& rig = loaded.rig;
  ASSERT_EQ(rig.cameras.size(), 4u);
  const Eigen::Vector3d outward[] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const char* names[] = {"front", "left", "rear", "right"};
  for (size_t i = 0; i < 4; ++i) {
    const Camera& c = rig.cameras[i];
    EXPECT_EQ(c.name, names[i]);
    EXPECT_EQ(c.model, "kannala_brandt");
    const Eigen::Vector3d axis = c.T_base_cam.linear().col(2);
    const double down_deg = std::asin(-axis.z()) * 180.0 / M_PI;
    EXPECT_GE(down_deg, 30.0) << c.name;
    EXPECT_LE(down_deg, 45.0 + 1e-9) << c.name;
    EXPECT_GT(axis.dot(outward[i]), 0.5) << c.name;
    EXPECT_NEAR(c.T_base_cam.linear().col(0).z(), 0.0, 1e-12) << c.name;  // no roll
    EXPECT_NEAR(c.T_base_cam.translation().z(), 0.9, 0.15) << c.name;
  }
  EXPECT_NEAR(rig.cameras[0].T_base_cam.translation().x(), 3.7, 1e-12);
  EXPECT_NEAR(rig.cameras[1].T_base_cam.translation().y(), 1.0, 1e-12);
  EXPECT_NEAR(rig.cameras[2].T_base_cam.translation().x(), -1.0, 1e-12);
  EXPECT_EQ(rig.bev.width_px, 1354);
  EXPECT_EQ(rig.bev.height_px, 1632);
  EXPECT_EQ(rig.bev.metres_per_pixel, 0.010524);
  ASSERT_TRUE(rig.wheels);
  ASSERT_TRUE(rig.imu);
  // The car's body (1.0 m behind to 3.8 m ahead of the axle, 1.8 m wide) lies inside the BEV.
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(3.8, 0.9), Eigen::Vector2d(-1.0, -0.9)}) {
    const Eigen::Vector2d uv = rig.bev.pixel_from_base(corner);
    EXPECT_GT(uv.x(), 0.0);
    EXPECT_LT(uv.x(), rig.bev.width_px - 1.0);
    EXPECT_GT(uv.y(), 0.0);
    EXPECT_LT(uv.y(), rig.bev.height_px - 1.0);
  }
}

TEST(RigLoader, TheBuiltInDefaultConfigurationsRigLoads) {
  const FakePluginSchemas schemas;
  const config::LoadedConfig c = config::load_config("", {}, &schemas);
  // The default takes its rig from the simulator, which renders with the built-in rig.
  EXPECT_EQ(load_rig("<built-in>/configs/rigs/sim_garage.yaml", c.config.rig.overrides, &schemas)
                .rig.cameras.size(),
            4u);
}

}  // namespace
}  // namespace avm::rig
