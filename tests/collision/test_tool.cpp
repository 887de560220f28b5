// The tool's collision shape (issue 15): the robot file's `tool.collision`
// becomes the collision model's body 8, "tool", through collision_model_for()
// (the one builder the CLI, the GUI and the studies use), and takes part in
// the pair rules, in_collision, the free arcs and the study cells.
//
// The hand case: flange at (0.5, 0, 0.10) m pointing down (rpy 180°, 0, 0),
// so the flange z axis is −z of the base. A cylinder of length L along the
// flange z axis from the flange face (centre at L/2) reaches down to
// z = 0.10 − L: it is in the table z ≤ 0 exactly when L ≥ 0.10 m. The arm
// without a tool is clear of the table there (the flange is 0.10 m above it
// and every link lies above the flange), in configuration 2 at ψ = 1 rad.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "analysis/core/input_error.hpp"
#include "analysis/io/robot_file.hpp"
#include "analysis/io/study_file.hpp"
#include "analysis/kinematics/ik.hpp"
#include "analysis/kinematics/kinematics.hpp"
#include "analysis/linalg/rotation.hpp"
#include "meshes/collision/clearance.hpp"
#include "meshes/collision/environment.hpp"
#include "meshes/collision/free_arcs.hpp"
#include "meshes/collision/study_environment.hpp"
#include "meshes/builtin_iiwa.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/test_support.hpp"
#include "tests/support/urdf_chain.hpp"

namespace swivel {
namespace {

namespace fs = std::filesystem;

const Pose kDown{rotation_from_rpy(Vec3(kPi, 0, 0)), Vec3(0.5, 0, 0.10)};

// A cylinder tool of radius 0.02 m along the flange z axis from the flange face.
ShapeSpec cylinder_tool(double length_m) {
  ShapeSpec s;
  s.kind = ShapeSpec::Kind::Cylinder;
  s.radius_m = 0.02;
  s.length_m = length_m;
  s.pose.p = Vec3(0, 0, 0.5 * length_m);
  return s;
}

Robot with_tool(const std::vector<ShapeSpec>& shapes) {
  Robot r = load_robot("iiwa7");
  r.tool_shapes = shapes;
  return r;
}

Joints down_q(const Robot& r, int gc = 2, double psi = 1.0) {
  const auto s = solve_ik(r, kDown, psi, gc);
  EXPECT_TRUE(s && s->within_limits);
  return s ? s->q : Joints::Zero();
}

std::string pair_name(const CollisionScene& s, int pair) {
  return pair < 0 ? "" : s.name(s.pairs[pair].a) + " - " + s.name(s.pairs[pair].b);
}

// A scratch folder per test (tests run in parallel under ctest -j).
struct TempDir {
  fs::path path;
  TempDir() {
    path = test::temp_path(std::string("tool_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream((path / name).string()) << text;
    return (path / name).string();
  }
};

// The shipped iiwa 7 robot file with `tool:` text appended.
std::string robot_text(const std::string& tool) {
  return test::slurp(std::string(SWIVEL_SOURCE_DIR) + "/assets/robots/iiwa7.yaml") + "\n" + tool;
}

const char* kCylinderTool =
    "tool:\n"
    "  position_m: [0, 0, 0.15]\n"
    "  rpy_deg: [0, 0, 0]\n"
    "  collision:\n"
    "    cylinder: {radius_m: 0.02, length_m: 0.15}\n"
    "    position_m: [0, 0, 0.075]\n";

}  // namespace

TEST(Tool, CollisionModelForAddsTheRobotFilesTool) {
  TempDir d;
  // An ASCII STL tetrahedron in millimetres.
  d.write("tip.stl",
          "solid tip\n"
          " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 10 0 0\n   vertex 0 10 0\n  endloop\n endfacet\n"
          " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 10\n   vertex 10 0 0\n  endloop\n endfacet\n"
          " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 10 0\n   vertex 0 0 10\n  endloop\n endfacet\n"
          " facet normal 1 1 1\n  outer loop\n   vertex 10 0 0\n   vertex 0 0 10\n   vertex 0 10 0\n  endloop\n endfacet\n"
          "endsolid tip\n");
  const std::string robot = d.write("robot.yaml", robot_text("tool:\n  position_m: [0, 0, 0.1]\n  rpy_deg: [0, 0, 0]\n"
                                                             "  collision:\n"
                                                             "    - {box: {size_m: [0.04, 0.04, 0.02]}, position_m: [0, 0, 0.01]}\n"
                                                             "    - {mesh: {file: tip.stl, scale: 0.001}, position_m: [0, 0, 0.02]}\n"));
  const Robot r = load_robot(robot);
  ASSERT_EQ(r.tool_shapes.size(), 2u);
  const CollisionModel m = collision_model_for(r);
  const CollisionBody& tool = m.bodies[kToolBody];
  EXPECT_EQ(tool.name, "tool");
  EXPECT_EQ(tool.body, 7);
  ASSERT_EQ(tool.shapes.size(), 2u);
  EXPECT_EQ(tool.shapes[0].kind, CollisionShape::Kind::Box);
  EXPECT_EQ(tool.shapes[0].size, Vec3(0.04, 0.04, 0.02));
  EXPECT_EQ(tool.shapes[1].kind, CollisionShape::Kind::Mesh);
  EXPECT_EQ(tool.shapes[1].triangles.size(), 4u);
  double top = 0;
  for (const Vec3& v : tool.shapes[1].vertices) top = std::max(top, v.z());
  EXPECT_NEAR(top, 0.010, 1e-7);  // 10 mm at scale 0.001
  EXPECT_TRUE(tool.shapes[1].geometry != nullptr);
  // The links are those of the built-in model, unchanged.
  const CollisionModel plain = builtin_collision_model(r);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(m.bodies[k].shapes.size(), plain.bodies[k].shapes.size());
  EXPECT_TRUE(plain.bodies[kToolBody].empty());
  const CollisionModel bare = builtin_collision_model(load_robot("iiwa7"));
  EXPECT_EQ(m.bodies[7].shapes.front().triangles.size(), bare.bodies[7].shapes.front().triangles.size());
  // The picture draws the same shapes on the flange (meshes/tool_visual.hpp).
  const RobotVisual v = builtin_iiwa_visual(r);
  int drawn = 0;
  for (const VisualPart& p : v.parts)
    if (p.name == "tool") {
      ++drawn;
      EXPECT_EQ(p.body, 7);
    }
  EXPECT_EQ(drawn, 2);
  EXPECT_EQ(v.parts.size(), builtin_iiwa_visual(load_robot("iiwa7")).parts.size() + 2);
  EXPECT_TRUE(collision_model_for(load_robot("iiwa7")).bodies[kToolBody].empty());
  // A mesh root without a URDF is an error, as on the command line.
  EXPECT_THROW(collision_model_for(r, "", "/tmp"), InputError);

  // A tool mesh that exists but is no mesh: one line naming the robot file, line and key.
  d.write("junk.stl", "this is not a mesh\n");
  const std::string bad = d.write("bad.yaml", robot_text("tool:\n  position_m: [0, 0, 0.1]\n  rpy_deg: [0, 0, 0]\n"
                                                         "  collision: {mesh: {file: junk.stl}}\n"));
  const Robot rb = load_robot(bad);  // the file exists: read when the collision model is built
  int line = 0;
  {
    const std::string t = test::slurp(bad);
    line = 1 + static_cast<int>(std::count(t.begin(), t.begin() + t.find("\n  collision: {mesh") + 1, '\n'));
  }
  try {
    collision_model_for(rb);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(bad + ":" + std::to_string(line) + ": tool.collision.mesh.file: cannot read mesh '" +
                            (d.path / "junk.stl").string() + "'",
                        0),
              0u)
        << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

// With a URDF's collision meshes the tool is added the same way (and drawn
// on the URDF's visuals).
TEST(Tool, UrdfCollisionModelGetsTheToolToo) {
  const std::string urdf = test::shared_urdf("iiwa7");
  if (urdf.empty()) GTEST_SKIP() << "../shared/robots/iiwa7 not found";
  const Robot r = with_tool({cylinder_tool(0.15)});
  const CollisionModel m = collision_model_for(r, urdf);
  EXPECT_EQ(m.source, urdf);
  ASSERT_EQ(m.bodies[kToolBody].shapes.size(), 1u);
  EXPECT_EQ(m.bodies[kToolBody].shapes[0].kind, CollisionShape::Kind::Cylinder);
  const Environment env = parse_environment("floor_z_m: 0\n", "cell.yaml");
  const CollisionScene s = make_scene(r, m, env);
  const Joints q = down_q(r);
  int pair = -1;
  EXPECT_TRUE(fcl_in_collision(s, q, &pair));
  EXPECT_EQ(pair_name(s, pair), "tool - floor");
  const Robot bare = load_robot("iiwa7");
  EXPECT_FALSE(fcl_in_collision(make_scene(bare, collision_model_for(bare, urdf), env), q));
  int drawn = 0;
  for (const VisualPart& p : load_urdf_visual(urdf, r).parts) drawn += p.name == "tool" && p.body == 7;
  EXPECT_EQ(drawn, 1);
}

// Pair rules with a tool: tool–link_7 adjacent; tool against every other
// link unless within padding at q = 0; tool against the floor and every
// obstacle unless allowed.
TEST(Tool, PairRules) {
  Environment env = parse_environment(
      "floor_z_m: 0\nobstacles:\n  - {name: wall, box: {size_m: [0.03, 1.2, 1.0]}, position_m: [0.6, 0, 0.55]}\n", "cell.yaml");
  auto reason = [](const CollisionScene& s, const std::string& a, const std::string& b) -> std::string {
    for (const auto& p : s.pairs)
      if ((s.name(p.a) == a && s.name(p.b) == b) || (s.name(p.a) == b && s.name(p.b) == a)) return "checked";
    for (const auto& e : s.excluded)
      if ((s.name(e.a) == a && s.name(e.b) == b) || (s.name(e.a) == b && s.name(e.b) == a)) return e.reason;
    return "none";
  };
  {
    const Robot r = with_tool({cylinder_tool(0.15)});
    const CollisionScene s = make_scene(r, collision_model_for(r), env);
    EXPECT_EQ(reason(s, "link_7", "tool"), "adjacent");
    for (int k = 0; k <= 6; ++k) EXPECT_EQ(reason(s, "link_" + std::to_string(k), "tool"), "checked") << k;
    EXPECT_EQ(reason(s, "tool", "floor"), "checked");
    EXPECT_EQ(reason(s, "tool", "wall"), "checked");
    // link_6 is checked because the tool is clear of it at q = 0.
    int link6 = 0;
    for (const auto& p : s.pairs)
      if (s.name(p.b) == "tool" && s.name(p.a) == "link_6") {
        ++link6;
        EXPECT_GT(pair_distance(s, p, part_poses(s, Joints::Zero())), 0.01);
      }
    EXPECT_EQ(link6, 1);
    // Without a tool there is no tool pair at all.
    const CollisionScene none = make_scene(load_robot("iiwa7"), collision_model_for(load_robot("iiwa7")), env);
    for (const auto& p : none.pairs) EXPECT_NE(none.name(p.b), "tool");
  }
  {
    // A ball around the wrist overlaps links 5 and 6 at q = 0: excluded, as
    // MoveIt's setup assistant does for parts that touch by design.
    ShapeSpec ball;
    ball.kind = ShapeSpec::Kind::Sphere;
    ball.radius_m = 0.08;
    ball.pose.p = Vec3(0, 0, -0.10);
    const Robot r = with_tool({ball});
    const CollisionScene s = make_scene(r, collision_model_for(r), env);
    EXPECT_EQ(reason(s, "link_6", "tool"), "touching at q = 0");
    EXPECT_EQ(reason(s, "link_7", "tool"), "adjacent");
    EXPECT_EQ(reason(s, "link_2", "tool"), "checked");
  }
  {
    env.allowed_contacts = {{"tool", "wall"}, {"floor", "tool"}, {"tool", "link_3"}};
    const Robot r = with_tool({cylinder_tool(0.15)});
    const CollisionScene s = make_scene(r, collision_model_for(r), env);
    EXPECT_EQ(reason(s, "tool", "wall"), "allowed_contacts");
    EXPECT_EQ(reason(s, "tool", "floor"), "allowed_contacts");
    EXPECT_EQ(reason(s, "link_3", "tool"), "allowed_contacts");
    EXPECT_EQ(reason(s, "link_7", "wall"), "checked");
  }
}

// The hand case above, by in_collision and by FCL alone.
TEST(Tool, ACylinderToolReachesTheTableByHand) {
  const Environment env = parse_environment("floor_z_m: 0\n", "cell.yaml");
  const Robot bare = load_robot("iiwa7");
  const Joints q = down_q(bare);
  const Pose flange = flange_pose(bare, q);
  ASSERT_LT((flange.p - kDown.p).norm(), 1e-9);
  ASSERT_LT((flange.R.col(2) - Vec3(0, 0, -1)).norm(), 1e-9);
  const CollisionScene none = make_scene(bare, collision_model_for(bare), env);
  EXPECT_FALSE(in_collision(none, q));
  EXPECT_FALSE(fcl_in_collision(none, q));
  for (const double L : {0.15, 0.105, 0.095, 0.05}) {
    const Robot r = with_tool({cylinder_tool(L)});
    const CollisionScene s = make_scene(r, collision_model_for(r), env);
    const bool expect = L >= 0.10;  // tip at z = 0.10 − L
    int pair = -1, fcl_pair = -1;
    EXPECT_EQ(in_collision(s, q, &pair), expect) << L;
    EXPECT_EQ(fcl_in_collision(s, q, &fcl_pair), expect) << L;
    if (expect) {
      EXPECT_EQ(pair_name(s, pair), "tool - floor");
      EXPECT_EQ(pair_name(s, fcl_pair), "tool - floor");
    }
    // The tool's distance to the table is the tip's height 0.10 − L
    // (the lowest point of a cylinder: its lower cap, clearance.cpp).
    for (size_t i = 0; i < s.pairs.size(); ++i)
      if (pair_name(s, int(i)) == "tool - floor") {
        EXPECT_NEAR(pair_distance(s, s.pairs[i], part_poses(s, q)), 0.10 - L, 1e-9) << L;
      }
  }
  // Allowed, the table no longer counts; a box tool of the same reach does.
  Environment allowed = env;
  allowed.allowed_contacts = {{"tool", "floor"}};
  const Robot r = with_tool({cylinder_tool(0.15)});
  const CollisionScene s = make_scene(r, collision_model_for(r), allowed);
  EXPECT_FALSE(in_collision(s, q));
  EXPECT_FALSE(fcl_in_collision(s, q));
  ShapeSpec box;
  box.kind = ShapeSpec::Kind::Box;
  box.size_m = Vec3(0.03, 0.03, 0.12);
  box.pose.p = Vec3(0, 0, 0.06);
  const Robot rb = with_tool({box});
  const CollisionScene sb = make_scene(rb, collision_model_for(rb), env);
  int pair = -1;
  EXPECT_TRUE(in_collision(sb, q, &pair));
  EXPECT_EQ(pair_name(sb, pair), "tool - floor");
  EXPECT_TRUE(fcl_in_collision(sb, q));
}

// A long tool among the links and a wall: in_collision is FCL's answer on
// random joint vectors, and the tool is the one that collides in some.
TEST(Tool, InCollisionIsFclsAnswerWithALongTool) {
  const Environment env = parse_environment(
      "floor_z_m: 0\nobstacles:\n  - {name: wall, box: {size_m: [0.03, 1.2, 1.0]}, position_m: [0.6, 0, 0.55]}\n", "cell.yaml");
  const Robot r = with_tool({cylinder_tool(0.4)});
  const CollisionScene s = make_scene(r, collision_model_for(r), env);
  std::mt19937_64 rng(15);
  int tool_link = 0, tool_env = 0, hits = 0;
  for (int i = 0; i < 400; ++i) {
    Joints q;
    for (int k = 0; k < 7; ++k) q[k] = std::uniform_real_distribution<double>(r.lower_rad[k], r.upper_rad[k])(rng);
    const bool ref = fcl_in_collision(s, q);
    ASSERT_EQ(in_collision(s, q), ref) << i;
    hits += ref;
    const PartPoses poses = part_poses(s, q);
    for (const auto& p : s.pairs)
      if ((s.name(p.a) == "tool" || s.name(p.b) == "tool") && pair_collides(s, p, poses)) {
        (s.parts[p.b].body >= 0 ? tool_link : tool_env) += 1;
      }
  }
  EXPECT_GT(hits, 0);
  EXPECT_GT(tool_link, 0);  // the tool against links 0..6
  EXPECT_GT(tool_env, 0);   // the tool against the floor or the wall
}

// A tilted cylinder tool's height above the table: pair_distance against
// the lowest of 20 000 points sampled on its caps' rims (the lowest point
// of a solid cylinder is on a rim), random joint vectors.
TEST(Tool, CylinderFloorDistanceIsTheLowestPoint) {
  const Environment env = parse_environment("floor_z_m: -0.5\n", "cell.yaml");
  const Robot r = with_tool({cylinder_tool(0.4)});
  const CollisionScene s = make_scene(r, collision_model_for(r), env);
  const CollisionShape& cyl = s.model.bodies[kToolBody].shapes.at(0);
  ASSERT_EQ(cyl.kind, CollisionShape::Kind::Cylinder);
  std::mt19937_64 rng(16);
  for (int i = 0; i < 50; ++i) {
    Joints q;
    for (int k = 0; k < 7; ++k) q[k] = std::uniform_real_distribution<double>(r.lower_rad[k], r.upper_rad[k])(rng);
    const PartPoses poses = part_poses(s, q);
    const Pose W = compose(poses.body[kToolBody], cyl.offset);
    double lowest = 1e9;
    for (int k = 0; k < 10000; ++k) {
      const double t = 2 * kPi * k / 10000;
      for (double z : {-0.5 * cyl.length, 0.5 * cyl.length})
        lowest = std::min(lowest, (W.R * Vec3(cyl.radius * std::cos(t), cyl.radius * std::sin(t), z) + W.p).z());
    }
    for (const auto& p : s.pairs)
      if (s.name(p.a) == "tool" && s.name(p.b) == "floor") {
        const double d = pair_distance(s, p, poses);
        EXPECT_LE(d, lowest + 0.5 + 1e-12) << i;                          // no sampled point is lower
        EXPECT_GE(d, lowest + 0.5 - cyl.radius * 2e-7 - 1e-12) << i;       // the samples' spacing (1 − cos(π/10⁴))·r
      }
  }
}

// Free arcs at the hand case: the tool does not move with ψ, so every
// joint-limit arc is blocked by tool – floor; allowed, the arcs are those of
// the arm without a tool. Checked by FCL at samples.
TEST(Tool, FreeArcsAreBlockedByTheToolOnTheTable) {
  const Environment env = parse_environment("floor_z_m: 0\n", "cell.yaml");
  const Robot r = with_tool({cylinder_tool(0.15)});
  const SwivelForms forms = swivel_forms(r, kDown);
  const FeasibleArcs limits = feasible_arcs(r, forms);
  const FreeArcs blocked = free_arcs(make_scene(r, collision_model_for(r), env), forms, limits);
  int arcs = 0;
  for (int gc = 0; gc < 8; ++gc) {
    EXPECT_TRUE(blocked.gc[gc].free.empty()) << gc;
    for (const BlockedArc& b : blocked.gc[gc].collisions) {
      ++arcs;
      EXPECT_EQ(b.a + " - " + b.b, "tool - floor") << gc;
    }
  }
  EXPECT_GT(arcs, 0);

  Environment allowed = env;
  allowed.allowed_contacts = {{"tool", "floor"}};
  const CollisionScene sa = make_scene(r, collision_model_for(r), allowed);
  const FreeArcs with = free_arcs(sa, forms, limits);
  const Robot bare = load_robot("iiwa7");
  const FreeArcs without = free_arcs(make_scene(bare, collision_model_for(bare), env), forms, limits);
  double free_measure = 0;
  for (int gc = 0; gc < 8; ++gc) {
    free_measure += measure(with.gc[gc].free);
    // The tool, clear of the links here, changes nothing else.
    EXPECT_NEAR(measure(with.gc[gc].free), measure(without.gc[gc].free), 1e-3) << gc;
    for (const Interval& iv : with.gc[gc].free)
      for (int k = 0; k <= 20; ++k) {
        const double psi = iv.lo + (iv.hi - iv.lo) * k / 20.0;
        EXPECT_FALSE(fcl_in_collision(sa, joints_at(r, forms, psi, gc).q)) << gc << " " << psi;
      }
  }
  EXPECT_GT(free_measure, 1.0);
}

// A study whose robot file has a tool: the study's cell collides with it.
TEST(Tool, StudyCellHasTheRobotFilesTool) {
  TempDir d;
  d.write("robot.yaml", robot_text(kCylinderTool));
  const std::string study = test::replace_once(test::slurp(std::string(SWIVEL_SOURCE_DIR) + "/assets/studies/seed001_pose.yaml"),
                                               "robot: iiwa7", "robot: robot.yaml");
  Study st = load_study(d.write("study.yaml", study));
  ASSERT_EQ(st.robot.tool_shapes.size(), 1u);
  const auto cell = study_environment(st);
  ASSERT_NE(cell, nullptr);
  EXPECT_EQ(cell->scene().model.bodies[kToolBody].shapes.size(), 1u);
  const Joints q = down_q(st.robot);
  std::string pair;
  EXPECT_TRUE(cell->collides(q, 0, &pair));
  EXPECT_NE(pair.find("tool"), std::string::npos) << pair;
  EXPECT_TRUE(cell->flange_collides(q, 0));  // the tool does not move with ψ
  // A study's own tool replaces the robot file's: TCP and shape.
  const std::string own = d.write(
      "own.yaml", study + "tool:\n  position_m: [0, 0, 0.2]\n  rpy_deg: [0, 0, 0]\n"
                          "  collision: {sphere: {radius_m: 0.05}, position_m: [0, 0, 0.2]}\n");
  Study so = load_study(own);
  ASSERT_EQ(so.robot.tool_shapes.size(), 1u);
  EXPECT_EQ(so.robot.tool_shapes[0].kind, ShapeSpec::Kind::Sphere);
  EXPECT_NEAR(so.robot.tool.p.z(), 0.2, 1e-15);
  const auto own_cell = study_environment(so);
  std::string own_pair;
  EXPECT_TRUE(own_cell->collides(q, 0, &own_pair));  // the ball reaches z = 0.10 − 0.2 + 0.05 < 0
  EXPECT_NE(own_pair.find("tool"), std::string::npos) << own_pair;
  Study tcp_only = load_study(d.write("tcp.yaml", study + "tool:\n  position_m: [0, 0, 0.2]\n  rpy_deg: [0, 0, 0]\n"));
  EXPECT_TRUE(tcp_only.robot.tool_shapes.empty());
  EXPECT_FALSE(study_environment(tcp_only)->collides(q, 0));
  // A bad shape in a study is one line naming the study file.
  try {
    load_study(d.write("bad.yaml", study + "tool:\n  position_m: [0, 0, 0.2]\n  rpy_deg: [0, 0, 0]\n"
                                           "  collision: {mesh: {file: none.stl}}\n"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tool.collision.mesh.file: cannot read"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("relative to the study file"), std::string::npos) << e.what();
  }
  // The same study on the plain iiwa 7: clear there.
  Study plain = load_study("seed001");
  EXPECT_FALSE(study_environment(plain)->collides(down_q(plain.robot), 0));
}

// ---- CLI --------------------------------------------------------------------

TEST(ToolCli, ArcsNameTheToolInABlockedArc) {
  TempDir d;
  const std::string robot = d.write("robot.yaml", robot_text(kCylinderTool));
  const std::string cell = d.write("cell.yaml", "floor_z_m: 0\n");
  const std::string pose = " --position 0.5,0,0.1 --rpy 3.141592653589793,0,0 --json --environment ";
  const auto res = test::run_swivel("arcs --robot " + robot + pose + cell);
  ASSERT_EQ(res.code, 0) << res.err;
  const auto j = nlohmann::json::parse(res.out);
  int blocked = 0;
  for (const auto& a : j["arcs"]) {
    EXPECT_TRUE(a["free"].empty());
    for (const auto& c : a["collisions"]) {
      ++blocked;
      EXPECT_EQ(c["pair"], nlohmann::json::array({"tool", "floor"}));
    }
  }
  EXPECT_GT(blocked, 0);
  EXPECT_TRUE(j["union_free"].empty());
  // Allowed, the arm's own arcs come back and no pair names the tool.
  const std::string allowed = d.write("allowed.yaml", "floor_z_m: 0\nallowed_contacts: [[tool, floor]]\n");
  const auto ok = test::run_swivel("arcs --robot " + robot + pose + allowed);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto k = nlohmann::json::parse(ok.out);
  EXPECT_FALSE(k["union_free"].empty());
  EXPECT_EQ(ok.out.find("\"tool\""), std::string::npos);
  // The table view names it too.
  const auto table = test::run_swivel("arcs --robot " + robot + " --position 0.5,0,0.1 --rpy 3.141592653589793,0,0 --environment " + cell);
  EXPECT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("by tool - floor"), std::string::npos) << table.out;
}

TEST(ToolCli, BadToolIsOneLineExitTwoNothingWritten) {
  TempDir d;
  const std::string text = robot_text(
      "tool:\n  position_m: [0, 0, 0.1]\n  rpy_deg: [0, 0, 0]\n  collision: {cylinder: {radius_m: 0.03, length: 0.1}}\n");
  const std::string robot = d.write("robot.yaml", text);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("\n  collision:") + 1, '\n'));
  const std::string cell = d.write("cell.yaml", "floor_z_m: 0\n");
  const std::string png = (d.path / "a.png").string();
  for (const std::string& args :
       {"arcs --robot " + robot + " --position 0.5,0,0.1 --rpy 3.1,0,0 --environment " + cell,
        "render --robot " + robot + " --q 0,0.5,0,-1.2,0,0.8,0 -o " + png}) {
    const auto res = test::run_swivel(args);
    EXPECT_EQ(res.code, 2) << args;
    EXPECT_TRUE(res.out.empty()) << res.out;
    EXPECT_EQ(test::line_count(res.err), 1) << res.err;
    EXPECT_EQ(res.err, robot + ":" + std::to_string(line) +
                           ": tool.collision.cylinder.length: unknown key (allowed: length_m, radius_m)\n");
  }
  EXPECT_FALSE(fs::exists(png));
  // A tool mesh that is no mesh: found when the collision model is built, still one line, exit 2.
  d.write("junk.stl", "not a mesh\n");
  const std::string junk = d.write("junk.yaml", robot_text("tool:\n  position_m: [0, 0, 0.1]\n  rpy_deg: [0, 0, 0]\n"
                                                           "  collision: {mesh: {file: junk.stl}}\n"));
  const auto res = test::run_swivel("arcs --robot " + junk + " --position 0.5,0,0.1 --rpy 3.1,0,0 --environment " + cell);
  EXPECT_EQ(res.code, 2);
  EXPECT_TRUE(res.out.empty()) << res.out;
  EXPECT_EQ(test::line_count(res.err), 1) << res.err;
  EXPECT_EQ(res.err.rfind(junk + ":" + std::to_string(line) + ": tool.collision.mesh.file: cannot read mesh", 0), 0u) << res.err;
}

}  // namespace swivel
