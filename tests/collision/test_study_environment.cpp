// A study's environment (meshes/collision/study_environment.hpp): the
// inline block keeps its line numbers, the adapter answers as the scene's
// own tests do, and an obstacle attached to the path moved by the robot's
// inverse motion gives what the obstacle moved in the file gives.
#include <gtest/gtest.h>

#include <random>

#include "analysis/core/input_error.hpp"
#include "analysis/io/study_file.hpp"
#include "analysis/linalg/rotation.hpp"
#include "analysis/io/robot_file.hpp"
#include "meshes/collision/clearance.hpp"
#include "meshes/collision/collision_model.hpp"
#include "meshes/collision/environment.hpp"
#include "meshes/collision/study_environment.hpp"

using namespace swivel;

namespace {

const char* kEnv =
    "floor_z_m: 0.0\n"
    "obstacles:\n"
    "  - {name: wall, box: {size_m: [0.03, 1.0, 0.8]}, position_m: [0.55, 0, 0.4]}\n"
    "  - {name: post, cylinder: {radius_m: 0.05, length_m: 1.2}, position_m: [0.1, 0.45, 0.6]}\n";

Joints random_q(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Joints q;
  for (int k = 0; k < 7; ++k) q[k] = u(rng);
  return q;
}

}  // namespace

TEST(StudyEnvironment, InlineBlockKeepsItsLineNumbers) {
  const std::string study = "name: t\nrobot: iiwa7\nenvironment:\n  floor_z_m: 0\n  padding_m: -1\nmetric:\n  kind: k_xx\n";
  const std::string text = inline_environment_text(study);
  std::string msg;
  try {
    parse_environment(text, "s.yaml");
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_EQ(msg.rfind("s.yaml:5: padding_m:", 0), 0u) << msg;
  // A flow mapping on the key's own line.
  const Environment e = parse_environment(inline_environment_text("name: t\nenvironment: {floor_z_m: 0.25}\n"), "s.yaml");
  ASSERT_TRUE(e.floor_z_m.has_value());
  EXPECT_EQ(*e.floor_z_m, 0.25);
}

TEST(StudyEnvironment, AdapterAnswersAsTheScene) {
  const Robot robot = load_robot("iiwa7");
  const CollisionScene scene = make_scene(robot, builtin_collision_model(robot), parse_environment(kEnv, "cell.yaml"));
  const SceneCollision cell(scene);
  std::mt19937 rng(11);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const Joints q = random_q(rng);
    const bool a = cell.collides(q, 0);
    EXPECT_EQ(a, in_collision(scene, q)) << i;
    hits += a;
    EXPECT_NEAR(cell.clearance(q), clearance(scene, q).distance_m, 1e-9) << i;
    // Within 2 cm: the distances' answer.
    EXPECT_EQ(cell.collides(q, 0.02), clearance(scene, q).distance_m <= 0.02) << i;
  }
  EXPECT_GT(hits, 0);
  EXPECT_LT(hits, 200);
}

TEST(StudyEnvironment, AttachedObstacleFollowsTheMotion) {
  const Robot robot = load_robot("iiwa7");
  const Environment env = parse_environment(kEnv, "cell.yaml");
  const CollisionModel model = builtin_collision_model(robot);
  const auto cell = std::make_shared<SceneCollision>(make_scene(robot, model, env), std::vector<std::string>{"wall"});
  // A yaw about the vertical and a lift: the wall moves, the post and the floor stay.
  const Pose motion{rotation_from_rpy({0, 0, 0.4}), Vec3(-0.05, 0.1, 0.2)};
  const auto moved = cell->moved_with_path(motion);
  Environment env2 = env;
  for (Obstacle& o : env2.obstacles)
    if (o.name == "wall") o.pose = compose(motion, o.pose);
  const CollisionScene reference = make_scene(robot, model, env2);
  const CollisionScene drawn = cell->scene_at(motion);
  std::mt19937 rng(5);
  int differ = 0;
  for (int i = 0; i < 200; ++i) {
    const Joints q = random_q(rng);
    EXPECT_EQ(moved->collides(q, 0), in_collision(reference, q)) << i;
    EXPECT_EQ(in_collision(drawn, q), in_collision(reference, q)) << i;
    EXPECT_NEAR(moved->clearance(q), clearance(reference, q).distance_m, 1e-7) << i;
    differ += moved->collides(q, 0) != cell->collides(q, 0);
  }
  EXPECT_GT(differ, 0);  // the motion mattered
  // Unknown names are one line.
  try {
    SceneCollision bad(make_scene(robot, model, env), {"lamp"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("path_obstacles: no obstacle 'lamp'"), std::string::npos) << e.what();
  }
}

TEST(StudyEnvironment, ShippedSeed000StudyHasItsCell) {
  Study st = load_study("seed000");
  const auto cell = study_environment(st);
  ASSERT_NE(cell, nullptr);
  EXPECT_TRUE(cell->scene().env.floor_z_m.has_value());
  ASSERT_NE(cell->scene().env.find("wall"), nullptr);
  EXPECT_EQ(st.path_obstacles, std::vector<std::string>{"wall"});
  EXPECT_GT(st.constraints.min_condition, 0);
  // The path's own flange rests on the wall (allowed); a flange under the table collides.
  const Study s1 = load_study("seed001");
  EXPECT_NE(study_environment(s1), nullptr);
}
