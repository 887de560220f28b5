// Collision-aware arcs (issue 15, meshes/collision): the environment file,
// the pair rules, the speed bound against finite differences, a sphere on
// the elbow circle (blocked arc by hand), and dense FCL sampling of the
// certified free arcs (zero unsound samples, boundaries to 1e-4 rad).
// SWIVEL_COLLISION_LONG=1 runs the long sampling (>= 50 poses at 0.05 deg),
// recorded in docs/reliability.md.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <tuple>

#include "analysis/core/input_error.hpp"
#include "analysis/kinematics/kinematics.hpp"
#include "analysis/io/robot_file.hpp"
#include "meshes/collision/clearance.hpp"
#include "meshes/collision/environment.hpp"
#include "meshes/collision/free_arcs.hpp"
#include "meshes/collision/motion_bound.hpp"
#include "meshes/collision/triangle_distance.hpp"
#include "meshes/collision/turning.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/test_support.hpp"
#include "tests/support/urdf_chain.hpp"

namespace swivel {
namespace {

const Robot& iiwa7() {
  static const Robot r = load_robot("iiwa7");
  return r;
}

std::string error_of(const std::string& yaml, const std::string& file = "env.yaml") {
  try {
    parse_environment(yaml, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EnvironmentFile, ReadsEveryKey) {
  const Environment env = parse_environment(R"(
floor_z_m: -0.01
padding_m: 0.005
self_collision: false
allowed_contacts: [[tool, wall], [link_7, floor]]
obstacles:
  - {name: wall, box: {size_m: [0.03, 1.2, 1.0]}, position_m: [0.6, 0, 0.55], rpy_deg: [0, 0, 90]}
  - {name: post, cylinder: {radius_m: 0.06, length_m: 1.4}, position_m: [0.15, 0.4, 0.7]}
  - {name: lamp, sphere: {radius_m: 0.08}, position_m: [0, 0, 1.35]}
)", "env.yaml");
  ASSERT_TRUE(env.floor_z_m);
  EXPECT_DOUBLE_EQ(*env.floor_z_m, -0.01);
  EXPECT_DOUBLE_EQ(env.padding_m, 0.005);
  EXPECT_FALSE(env.self_collision);
  ASSERT_EQ(env.obstacles.size(), 3u);
  EXPECT_EQ(env.obstacles[0].shape, Obstacle::Shape::Box);
  EXPECT_NEAR(env.obstacles[0].pose.R(1, 0), 1.0, 1e-12);  // 90 deg about z
  EXPECT_EQ(env.obstacles[1].shape, Obstacle::Shape::Cylinder);
  EXPECT_DOUBLE_EQ(env.obstacles[1].length_m, 1.4);
  EXPECT_EQ(env.obstacles[2].shape, Obstacle::Shape::Sphere);
  EXPECT_TRUE(env.allowed("wall", "tool"));
  EXPECT_TRUE(env.allowed("floor", "link_7"));
  EXPECT_FALSE(env.allowed("wall", "link_7"));
}

TEST(EnvironmentFile, ReadsAMeshWithScale) {
  const std::string dir = test::temp_path("env_mesh");
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir + "/tet.stl");
    f << "solid t\n";
    const double v[4][3] = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 0}, {0, 0, 1000}};
    const int t[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (auto& tri : t) {
      f << "facet normal 0 0 0\nouter loop\n";
      for (int k : tri) f << "vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
      f << "endloop\nendfacet\n";
    }
    f << "endsolid t\n";
  }
  const Environment env = parse_environment("obstacles:\n  - {name: fixture, mesh: {file: tet.stl, scale: 0.001}}\n", dir + "/env.yaml");
  ASSERT_EQ(env.obstacles.size(), 1u);
  ASSERT_TRUE(env.obstacles[0].mesh);
  EXPECT_NEAR(env.obstacles[0].mesh->bounds().hi.maxCoeff(), 1.0f, 1e-6f);
  std::filesystem::remove_all(dir);
}

TEST(EnvironmentFile, BadInputIsOneLineNamingFileLineAndKey) {
  struct Case {
    const char* yaml;
    const char* expect;
  } cases[] = {
      {"floor: 0\n", "env.yaml:1: floor: unknown key (allowed: allowed_contacts, floor_z_m, obstacles, padding_m, self_collision)"},
      {"floor_z_m: low\n", "env.yaml:1: floor_z_m: must be a finite number"},
      {"floor_z_m: 20\n", "env.yaml:1: floor_z_m: out of range, got 20 (allowed: -10..10 m)"},
      {"padding_m: -1\n", "env.yaml:1: padding_m: out of range"},
      {"self_collision: maybe\n", "env.yaml:1: self_collision: must be true or false (allowed: true, false)"},
      {"obstacles:\n  - {name: a}\n", "env.yaml:2: obstacles[0]: no shape given (allowed: exactly one of box, cylinder, sphere, mesh)"},
      {"obstacles:\n  - {name: a, box: {size_m: [1, 1, 1]}, sphere: {radius_m: 1}}\n", "more than one shape given"},
      {"obstacles:\n  - {name: a, box: {size_m: [1, 0, 1]}}\n", "obstacles[0].box.size_m[1]: out of range, got 0"},
      {"obstacles:\n  - {name: a, box: {size: [1, 1, 1]}}\n", "obstacles[0].box.size: unknown key (allowed: size_m)"},
      {"obstacles:\n  - {name: a, sphere: {radius_m: 0.1}, color: red}\n", "obstacles[0].color: unknown key"},
      {"obstacles:\n  - {name: link_3, sphere: {radius_m: 0.1}}\n", "obstacles[0].name: 'link_3' names a part of the robot"},
      {"obstacles:\n  - {name: 'a b', sphere: {radius_m: 0.1}}\n", "is not a plain name"},
      {"obstacles:\n  - {name: a, sphere: {radius_m: 0.1}}\n  - {name: a, sphere: {radius_m: 0.1}}\n", "env.yaml:3: obstacles[1].name: 'a' is used twice"},
      {"obstacles:\n  - {name: a, cylinder: {radius_m: 0.1}}\n", "obstacles[0].cylinder.length_m: missing"},
      {"obstacles:\n  - {name: a, sphere: {radius_m: 0.1}, position_m: [0, 0]}\n", "obstacles[0].position_m: must be a list of 3 numbers"},
      {"obstacles:\n  - {name: a, mesh: {file: nothere.stl}}\n", "obstacles[0].mesh.file: cannot read"},
      {"allowed_contacts: [[tool, shelf]]\n", "env.yaml:1: allowed_contacts[0][1]: 'shelf' names nothing (allowed: floor, tool, link_0..link_7)"},
      {"allowed_contacts: [tool]\n", "allowed_contacts[0]: must be a pair [a, b]"},
      {"allowed_contacts: [[tool, tool]]\n", "with itself"},
      {"obstacles: {a: 1}\n", "obstacles: must be a list of obstacles"},
      {"[1, 2\n", "env.yaml:2: (yaml):"},
      {"", "env.yaml:1: (file): empty environment file"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(c.yaml);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.yaml << " -> " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("env.yaml:", 0), 0u) << msg;
  }
}

Environment three_obstacles(double floor_z = 0.0) {
  return parse_environment(R"(
obstacles:
  - {name: wall, box: {size_m: [0.04, 1.2, 1.0]}, position_m: [0.62, 0, 0.55], rpy_deg: [0, 0, 10]}
  - {name: post, cylinder: {radius_m: 0.05, length_m: 1.4}, position_m: [0.1, 0.45, 0.7]}
  - {name: lamp, sphere: {radius_m: 0.09}, position_m: [-0.25, -0.3, 0.95]}
floor_z_m: )" + std::to_string(floor_z) + "\n", "three.yaml");
}

TEST(CollisionScene, PairRules) {
  Environment env = three_obstacles();
  env.allowed_contacts.emplace_back("link_7", "wall");
  const CollisionScene s = make_scene(iiwa7(), builtin_collision_model(iiwa7()), env);
  auto has = [&](const std::string& a, const std::string& b) {
    for (const auto& p : s.pairs)
      if ((s.name(p.a) == a && s.name(p.b) == b) || (s.name(p.a) == b && s.name(p.b) == a)) return true;
    return false;
  };
  for (int k = 0; k < 7; ++k) EXPECT_FALSE(has("link_" + std::to_string(k), "link_" + std::to_string(k + 1))) << "adjacent " << k;
  for (const char* o : {"floor", "wall", "post", "lamp"}) {
    EXPECT_FALSE(has("link_0", o)) << o;
    for (int k = 1; k <= 7; ++k)
      if (!(k == 7 && std::string(o) == "wall")) {
        EXPECT_TRUE(has("link_" + std::to_string(k), o)) << k << " " << o;
      }
  }
  EXPECT_FALSE(has("link_7", "wall"));
  // Non-adjacent links are checked unless touching at q = 0, and none of the
  // checked ones touches there.
  const PartPoses zero = part_poses(s, Joints::Zero());
  int self = 0;
  for (const auto& p : s.pairs)
    if (s.parts[p.b].body >= 0) {
      ++self;
      EXPECT_GT(pair_distance(s, p, zero), 0.0) << s.name(p.a) << " " << s.name(p.b);
    }
  for (const auto& e : s.excluded) {
    if (e.reason == "touching at q = 0") {
      EXPECT_LE(pair_distance(s, {e.a, e.b}, zero), 0.0);
    }
  }
  EXPECT_GE(self, 10);  // e.g. link_1 with link_4..7, link_2 with link_5..7
  EXPECT_TRUE(has("link_2", "link_7"));
  // self_collision: false drops all link pairs.
  env.self_collision = false;
  const CollisionScene s2 = make_scene(iiwa7(), builtin_collision_model(iiwa7()), env);
  for (const auto& p : s2.pairs) EXPECT_LT(s2.parts[p.b].body, 0);
}

// The speed bound holds: finite-difference speeds of every hull point of
// every moving body stay below the bound of the window around ψ.
TEST(MotionBound, BoundsFiniteDifferenceSpeeds) {
  const Robot& r = iiwa7();
  const CollisionScene s = make_scene(r, builtin_collision_model(r, 0.02), Environment{});
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> upsi(-kPi, kPi);
  int checked = 0;
  for (int pose = 0; pose < 12; ++pose) {
    const Joints q0 = test::random_q_within(r, rng);
    const SwivelForms forms = swivel_forms(r, flange_pose(r, q0));
    if (forms.reach != Reach::Ok) continue;
    for (int gc = 0; gc < 8; ++gc) {
      const MotionBound mb = motion_bound(s, forms, gc);
      for (int t = 0; t < 6; ++t) {
        const double psi = upsi(rng), h = 1e-6;
        const IkSolution a = joints_at(r, forms, psi - h, gc), b = joints_at(r, forms, psi + h, gc);
        if (a.singular || b.singular || test::joints_diff(a.q, b.q) > 0.1) continue;  // a branch break
        const PartPoses pa = part_poses(s, a.q), pb = part_poses(s, b.q);
        const auto bound = mb.speeds(psi, 2 * h);
        const auto rates = mb.joint_rates(psi, 2 * h);
        for (int j = 1; j <= 7; ++j)
          EXPECT_LE(test::angle_diff(b.q[j - 1], a.q[j - 1]) / (2 * h), rates[j] * (1 + 1e-6) + 1e-7) << "q" << j << " gc " << gc;
        for (int k = 0; k <= 8; ++k)
          for (const CollisionShape& sh : s.model.bodies[k].shapes)
            for (size_t v = 0; v < sh.vertices.size(); v += 7) {
              const Vec3 x = sh.offset.R * sh.vertices[v] + sh.offset.p;
              const double speed = ((pb.body[k].R * x + pb.body[k].p) - (pa.body[k].R * x + pa.body[k].p)).norm() / (2 * h);
              EXPECT_LE(speed, bound[k] * (1 + 1e-6) + 1e-7) << "body " << k << " gc " << gc << " psi " << psi;
              ++checked;
            }
        // Relative speeds of link pairs: body b's points seen from body a.
        for (int ka = 0; ka <= 7; ++ka)
          for (int kb = ka + 1; kb <= 7; ++kb) {
            const double rel = mb.chain_speed(ka, kb, psi, 2 * h);
            EXPECT_LE(mb.relative_speed(ka, kb, psi, 2 * h), bound[ka] + bound[kb] + 1e-12);
            const Pose A0 = inverse(pa.body[ka]), A1 = inverse(pb.body[ka]);
            for (const CollisionShape& sh : s.model.bodies[kb].shapes)
              for (size_t v = 0; v < sh.vertices.size(); v += 11) {
                const Vec3 x = sh.offset.R * sh.vertices[v] + sh.offset.p;
                const Vec3 xa = A0.R * (pa.body[kb].R * x + pa.body[kb].p) + A0.p;
                const Vec3 xb = A1.R * (pb.body[kb].R * x + pb.body[kb].p) + A1.p;
                EXPECT_LE((xb - xa).norm() / (2 * h), rel * (1 + 1e-6) + 1e-7) << ka << "-" << kb << " gc " << gc;
                ++checked;
              }
          }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

// Links 3 and 4 turn about the S–W line (turning.hpp): their points at
// ψ₀ + δ, from the IK and FK, are Turning's rotation of those at ψ₀; the
// closed-form windows of two balls and of a ball above a plane hold at
// every δ of a dense grid inside them and fail just outside (where finite),
// both ways and ahead only.
TEST(Turning, LinksThreeAndFourTurnAboutTheShoulderWristLine) {
  const Robot& r = iiwa7();
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> upsi(-kPi, kPi), u(-1, 1);
  int checked = 0, windows = 0, finite = 0;
  for (int pose = 0; pose < 10; ++pose) {
    const Joints q0 = test::random_q_within(r, rng);
    const SwivelForms forms = swivel_forms(r, flange_pose(r, q0));
    if (forms.reach != Reach::Ok) continue;
    const Turning turning{forms.shoulder, forms.u_sw};
    for (int gc = 0; gc < 8; ++gc) {
      const double psi = upsi(rng), delta = 0.7 * u(rng);
      const IkSolution a = joints_at(r, forms, psi, gc), b = joints_at(r, forms, psi + delta, gc);
      if (a.singular || b.singular) continue;
      const ArmFrames fa = fk(r, a.q), fb = fk(r, b.q);
      for (int k : {3, 4}) {
        const Vec3 local(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
        const Vec3 x0 = fa.frames[k].R * local + fa.frames[k].p, x1 = fb.frames[k].R * local + fb.frames[k].p;
        const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
        double A, P, Q;
        turning.along(x0, n, A, P, Q);
        EXPECT_NEAR(n.dot(x1), A + P * std::cos(delta) + Q * std::sin(delta), 1e-12) << "body " << k << " gc " << gc;
        ++checked;
      }
      // Windows: a turning ball (around a point of link 3) against a fixed ball and a plane.
      const Vec3 c = fa.frames[3].R * Vec3(0.05, 0, 0.1) + fa.frames[3].p;
      const Vec3 y = c + Vec3(u(rng), u(rng), u(rng)).normalized() * (0.1 + 0.2 * std::abs(u(rng)));
      const double rc = 0.03, ry = 0.04, g = 0.001;
      const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
      const double h = n.dot(c) - rc - g - 0.05 * std::abs(u(rng));  // c's ball above the plane by up to 5 cm
      const double wb = turning.balls(c, rc, y, ry, g), wp = turning.above(std::array<Vec3, 1>{c}, rc, n, h, g);
      auto at = [&](double d) {
        const Vec3 rr = c - forms.shoulder, par = forms.u_sw * forms.u_sw.dot(rr), perp = rr - par;
        return Vec3(forms.shoulder + par + std::cos(d) * perp + std::sin(d) * forms.u_sw.cross(perp));
      };
      const std::function<bool(double)> ball_apart = [&](double d) { return (at(d) - y).norm() > rc + ry + g - 1e-12; };
      const std::function<bool(double)> plane_apart = [&](double d) { return n.dot(at(d)) - rc > h + g - 1e-12; };
      for (const auto& [w, apart] : {std::pair{wb, ball_apart}, std::pair{wp, plane_apart}}) {
        ++windows;
        const double span = std::min(w, kPi);
        for (int i = -200; i <= 200; ++i) EXPECT_TRUE(apart(span * i / 200.0)) << "inside the window " << w;
        if (w < kPi) {
          ++finite;
          EXPECT_FALSE(apart(w + 1e-6) && apart(-w - 1e-6)) << "the window " << w << " could be wider";
        }
      }
      // Ahead only (the march's windows): they hold on [0, w], fail just after, and are never narrower.
      Turning ahead = turning;
      ahead.ahead_only = true;
      const double ab = ahead.balls(c, rc, y, ry, g), ap = ahead.above(std::array<Vec3, 1>{c}, rc, n, h, g);
      for (const auto& [w, w_both, apart] : {std::tuple{ab, wb, ball_apart}, std::tuple{ap, wp, plane_apart}}) {
        EXPECT_GE(w, w_both);
        const double span = std::min(w, 2 * kPi);
        for (int i = 0; i <= 400; ++i) EXPECT_TRUE(apart(span * i / 400.0)) << "inside the window ahead " << w;
        if (w < 2 * kPi) {
          EXPECT_FALSE(apart(w + 1e-6)) << "the window ahead " << w << " could be wider";
        }
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(windows, 100);
  EXPECT_GT(finite, 30);
}

// shared_mask() (PoseShare): two configurations that agree on the bits of a
// pair's mask pose its two parts alike relative to each other (the world
// for obstacles and the floor, body −1), at every ψ, to 1e-12 — and a bit
// left out of a mask does change some pair (the masks are no wider than
// needed on these poses).
TEST(FreeArcs, ConfigurationsShareTheMotionOfTheirPairs) {
  const Robot& r = iiwa7();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> upsi(-kPi, kPi);
  int checked = 0;
  std::array<bool, 3> bit_matters{};
  for (int pose = 0; pose < 10; ++pose) {
    const SwivelForms forms = swivel_forms(r, flange_pose(r, test::random_q_within(r, rng)));
    if (forms.reach != Reach::Ok) continue;
    for (int k = 0; k < 20; ++k) {
      const double psi = upsi(rng);
      std::array<ArmFrames, 8> f;
      bool singular = false;
      for (int gc = 0; gc < 8; ++gc) {
        const IkSolution s = joints_at(r, forms, psi, gc);
        singular |= s.singular;
        f[gc] = fk(r, s.q);
      }
      if (singular) continue;
      auto pose_of = [&](int gc, int body) { return body < 0 ? Pose{} : f[gc].frames[std::min(body, 7)]; };
      for (int a = -1; a <= 8; ++a)
        for (int b = a + 1; b <= 8; ++b) {
          const int mask = shared_mask(a, b);
          for (int g = 0; g < 8; ++g)
            for (int h = g + 1; h < 8; ++h) {
              const Pose x = compose(inverse(pose_of(g, a)), pose_of(g, b)), y = compose(inverse(pose_of(h, a)), pose_of(h, b));
              const double diff = (x.R - y.R).norm() + (x.p - y.p).norm();
              if ((g & mask) == (h & mask)) {
                EXPECT_LT(diff, 1e-12) << "bodies " << a << ", " << b << " in gc " << g << " and " << h;
                ++checked;
              } else if (diff > 1e-6) {
                for (int bit = 0; bit < 3; ++bit)
                  if (((g ^ h) & mask) == (1 << bit)) bit_matters[bit] = true;
              }
            }
        }
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_TRUE(bit_matters[0] && bit_matters[1] && bit_matters[2]);
}

// The speed bounds of the 4 configurations of one elbow are the same
// (free_arcs.cpp makes them once per elbow): joint rates, body speeds and
// every sphere's lever arms, to rounding (1e-12 relative; the bounds carry
// 1e-12 of slack, motion_bound.cpp).
TEST(FreeArcs, SpeedBoundsDependOnTheElbowOnly) {
  const Robot& r = iiwa7();
  const CollisionScene s = make_scene(r, builtin_collision_model(r, 0.02), Environment{});
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> upsi(-kPi, kPi), uh(0, 0.3);
  int compared = 0;
  for (int pose = 0; pose < 10; ++pose) {
    const SwivelForms forms = swivel_forms(r, flange_pose(r, test::random_q_within(r, rng)));
    if (forms.reach != Reach::Ok) continue;
    for (int gc = 0; gc < 8; ++gc) {
      const MotionBound a = motion_bound(s, forms, gc & 2), b = motion_bound(s, forms, gc);
      auto same = [&](const auto& x, const auto& y) {
        ASSERT_EQ(x.size(), y.size());
        for (size_t i = 0; i < x.size(); ++i) {
          if (std::isfinite(x[i]) || std::isfinite(y[i])) {
            EXPECT_NEAR(x[i], y[i], 1e-12 * (1 + std::abs(x[i]))) << "gc " << gc << ", " << i;
          }
        }
      };
      for (int k = 0; k < 9; ++k) {
        std::vector<double> la, lb;
        for (size_t i = 0; i < s.parts[k].cover.size(); ++i) {
          la.insert(la.end(), {a.world(k, i), a.s(k, i), a.j3(k, i)});
          lb.insert(lb.end(), {b.world(k, i), b.s(k, i), b.j3(k, i)});
        }
        same(la, lb);
      }
      for (int t = 0; t < 20; ++t) {
        const double psi = upsi(rng), h = uh(rng);
        same(a.joint_rates(psi, h), b.joint_rates(psi, h));
        same(a.speeds(psi, h), b.speeds(psi, h));
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 500);
}

// separating_normal(): the plane n·y = solid_support(n) has the solid on
// one side (every sampled surface point below it) and, for spheres and the
// sides of cylinders, the whole triangle on the other; for boxes (a few
// alternating projections) at least most of the time.
TEST(Turning, SeparatingPlanesOfTrianglesAndSolids) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  CollisionShape box, cyl, sph;
  box.kind = CollisionShape::Kind::Box, box.size = Vec3(0.2, 0.1, 0.3);
  cyl.kind = CollisionShape::Kind::Cylinder, cyl.radius = 0.06, cyl.length = 0.5;
  sph.kind = CollisionShape::Kind::Sphere, sph.radius = 0.08;
  Pose T;
  T.R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  T.p = Vec3(0.3, -0.2, 0.5);
  int separated[3] = {0, 0, 0}, tried[3] = {0, 0, 0};
  for (int k = 0; k < 3000; ++k) {
    const int which = k % 3;
    const CollisionShape& s = which == 0 ? box : which == 1 ? cyl : sph;
    const Vec3 c = T.p + 0.4 * Vec3(u(rng), u(rng), u(rng));
    const Triangle3 t{c + 0.05 * Vec3(u(rng), u(rng), u(rng)), c + 0.05 * Vec3(u(rng), u(rng), u(rng)), c + 0.05 * Vec3(u(rng), u(rng), u(rng))};
    const Triangle3 local{T.R.transpose() * (t[0] - T.p), T.R.transpose() * (t[1] - T.p), T.R.transpose() * (t[2] - T.p)};
    const double d = triangle_solid_distance(local, s);
    if (!(d > 1e-3)) continue;
    const Vec3 n = separating_normal(t, s, T);
    ASSERT_NEAR(n.norm(), 1.0, 1e-12);
    const double h = solid_support(s, T, n);
    // The support is the solid's farthest point along n: points of the solid are below, one is on it.
    for (int i = 0; i < 50; ++i) {
      const Vec3 x = nearest_on_solid(s, T, T.p + Vec3(u(rng), u(rng), u(rng)));  // a point of the solid
      EXPECT_LE(n.dot(x), h + 1e-12);
    }
    // …and its farthest points reach it: the box's corners, the cylinder's rims (3600 points each), the sphere's pole.
    double reach = -1e9;
    if (which == 0) {
      for (int c = 0; c < 8; ++c)
        reach = std::max(reach, n.dot(T.R * Vec3(c & 1 ? 0.1 : -0.1, c & 2 ? 0.05 : -0.05, c & 4 ? 0.15 : -0.15) + T.p));
    } else if (which == 1) {
      for (int i = 0; i < 3600; ++i)
        for (double z : {-0.25, 0.25})
          reach = std::max(reach, n.dot(T.R * Vec3(0.06 * std::cos(i * kPi / 1800), 0.06 * std::sin(i * kPi / 1800), z) + T.p));
    } else {
      reach = n.dot(T.p + 0.08 * n);
    }
    EXPECT_NEAR(reach, h, 1e-7) << which;
    ++tried[which];
    const bool side = which == 1 ? triangle_cylinder_distance(local, cyl.radius, cyl.length).exact : true;
    const bool apart = std::min({n.dot(t[0]), n.dot(t[1]), n.dot(t[2])}) > h;
    separated[which] += apart;
    if (which == 2 || (which == 1 && side)) {
      EXPECT_TRUE(apart) << k;
    }
  }
  for (int w = 0; w < 3; ++w) EXPECT_GT(tried[w], 200) << w;
  EXPECT_GT(separated[0], 0.9 * tried[0]);
}

// The sphere covers contain the geometry: every triangle lies in one leaf
// sphere, every node's sphere contains its children's; the ball–primitive
// distances are lower bounds (points on the obstacles' surfaces).
TEST(SphereCover, ContainsTheGeometry) {
  const Robot& r = iiwa7();
  const CollisionScene s = make_scene(r, builtin_collision_model(r, 0.02), three_obstacles());
  int leaves_checked = 0;
  for (int k = 0; k < 9; ++k) {
    const ScenePart& p = s.parts[k];
    // Every node's sphere contains the geometry below it: the triangles of
    // the mesh leaves, the spheres of the primitive leaves.
    std::function<void(size_t, int)> below = [&](size_t n, int c) {
      const CoverNode& child = p.cover[c];
      const CoverSphere& ball = p.cover[n].sphere;
      if (child.children == 0 && child.triangles == 0) {
        EXPECT_LE((child.sphere.centre - ball.centre).norm() + child.sphere.radius, ball.radius + 1e-12) << k;
      }
      if (child.children == 0) {
        for (int t = child.first_triangle; t < child.first_triangle + child.triangles; ++t)
          for (const Vec3& v : p.cover_triangles[t]) EXPECT_LE((v - ball.centre).norm(), ball.radius + 1e-12) << k;
      }
      for (int g = child.first_child; g < child.first_child + child.children; ++g) below(n, g);
    };
    for (size_t n = 0; n < p.cover.size(); ++n)
      for (int c = p.cover[n].first_child; c < p.cover[n].first_child + p.cover[n].children; ++c) below(n, c);
    for (const CollisionShape& sh : p.shapes)
      for (const auto& t : sh.triangles) {
        bool inside = false;
        for (const CoverNode& node : p.cover) {
          if (node.children) continue;
          bool all = true;
          for (uint32_t v : t) all &= (sh.offset.R * sh.vertices[v] + sh.offset.p - node.sphere.centre).norm() <= node.sphere.radius;
          if (all) inside = true;
        }
        EXPECT_TRUE(inside) << "body " << k;
        ++leaves_checked;
      }
  }
  EXPECT_GT(leaves_checked, 1000);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (size_t part = 9; part < s.parts.size(); ++part) {
    if (s.parts[part].floor) continue;
    const CollisionShape& sh = s.parts[part].shapes[0];
    for (int t = 0; t < 2000; ++t) {
      // A point on the solid's surface, and a ball somewhere near it.
      Vec3 x(u(rng), u(rng), u(rng));
      if (sh.kind == CollisionShape::Kind::Box) {
        const int axis = t % 3;
        x = x.cwiseProduct(0.5 * sh.size);
        x[axis] = (x[axis] < 0 ? -0.5 : 0.5) * sh.size[axis];
      } else if (sh.kind == CollisionShape::Kind::Cylinder) {
        const double a = kPi * u(rng);
        x = t % 3 ? Vec3(sh.radius * std::cos(a), sh.radius * std::sin(a), 0.5 * sh.length * x.z())
                  : Vec3(sh.radius * x.x() * std::cos(a), sh.radius * x.x() * std::sin(a), 0.5 * sh.length * (x.z() < 0 ? -1 : 1));
      } else {
        x = sh.radius * x.normalized();
      }
      const Vec3 xb = sh.offset.R * x + sh.offset.p;
      const Vec3 c = xb + 0.3 * Vec3(u(rng), u(rng), u(rng));
      const double rad = 0.05 * (1 + u(rng));
      EXPECT_LE(ball_primitive_distance(c, rad, sh, sh.offset), (c - xb).norm() - rad + 1e-12) << s.name(part);
    }
  }
}

// The local levers bound the motion of every vertex of the sphere they
// belong to, against finite differences: in the world (factors()), its
// vertical part (floor_factors()) and, for link pairs, in the earlier
// body's frame (the chain: own axis, S, W levers of the later body's
// sphere; joint 3's axis for body 4).
TEST(MotionBound, LocalLeversBoundFiniteDifferenceSpeeds) {
  const Robot& r = iiwa7();
  const CollisionScene s = make_scene(r, builtin_collision_model(r, 0.02), Environment{});
  std::mt19937_64 rng(1515);
  std::uniform_real_distribution<double> upsi(-kPi, kPi);
  long checked = 0;
  for (int pose = 0; pose < 8; ++pose) {
    const Joints q0 = test::random_q_within(r, rng);
    const SwivelForms forms = swivel_forms(r, flange_pose(r, q0));
    if (forms.reach != Reach::Ok) continue;
    for (int gc = 0; gc < 8; ++gc) {
      const MotionBound mb = motion_bound(s, forms, gc);
      for (int t = 0; t < 4; ++t) {
        const double psi = upsi(rng), h = 1e-6;
        const IkSolution a = joints_at(r, forms, psi - h, gc), b = joints_at(r, forms, psi + h, gc);
        if (a.singular || b.singular || test::joints_diff(a.q, b.q) > 0.1) continue;
        const PartPoses pa = part_poses(s, a.q), pb = part_poses(s, b.q);
        const std::array<double, 8> Q = mb.joint_rates(psi, 2 * h);
        const auto F = mb.factors(Q), G = mb.floor_factors(Q);
        for (int k = 0; k <= 8; ++k) {
          const ScenePart& part = s.parts[k];
          for (size_t n = 0; n < part.cover.size(); ++n) {
            const CoverSphere& sp = part.cover[n].sphere;
            for (const CollisionShape& sh : part.shapes)
              for (size_t v = 0; v < sh.vertices.size(); v += 3) {
                const Vec3 x = sh.offset.R * sh.vertices[v] + sh.offset.p;
                if ((x - sp.centre).norm() > sp.radius) continue;
                const Vec3 vel = ((pb.body[k].R * x + pb.body[k].p) - (pa.body[k].R * x + pa.body[k].p)) / (2 * h);
                const double w = mb.world(k, n);
                EXPECT_LE(vel.norm(), F[k] * w * (1 + 1e-6) + 1e-7) << "body " << k << " node " << n;
                EXPECT_LE(std::abs(vel.z()), G[k] * w * (1 + 1e-6) + 1e-7) << "floor, body " << k << " node " << n;
                ++checked;
                for (int ka = 0; ka < std::min(k, 8); ++ka) {  // b = k is the later body
                  const int cb = k == kToolBody ? 7 : k;
                  if (ka >= cb) continue;
                  double bound = (cb == 4 ? 0.0 : Q[cb]) * mb.axis(k, n);
                  for (int m = ka + 1; m < cb; ++m)
                    bound += Q[m] * (m == 3 && cb == 4 ? mb.j3(k, n) : m <= 3 ? mb.s(k, n) : mb.w(k, n));
                  const Pose A0 = inverse(pa.body[ka]), A1 = inverse(pb.body[ka]);
                  const Vec3 xa = A0.R * (pa.body[k].R * x + pa.body[k].p) + A0.p, xb = A1.R * (pb.body[k].R * x + pb.body[k].p) + A1.p;
                  EXPECT_LE((xb - xa).norm() / (2 * h), bound * (1 + 1e-6) + 1e-7) << ka << "-" << k << " node " << n;
                  ++checked;
                }
              }
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 100000);
}

// The distance of a mesh part to a cylinder or sphere obstacle (branch and
// bound over the cover, GJK per remaining triangle) is FCL's own.
TEST(Clearance, CoverPrimitiveDistanceIsFcls) {
  const Robot& r = iiwa7();
  const CollisionScene s = make_scene(r, builtin_collision_model(r, 0.02), three_obstacles(0.0));
  std::mt19937_64 rng(3);
  int compared = 0, touching = 0;
  for (int t = 0; t < 300; ++t) {
    const PartPoses poses = part_poses(s, test::random_q_within(r, rng));
    for (const CheckedPair& p : s.pairs) {
      const std::string& b = s.name(p.b);
      if (b != "post" && b != "lamp") continue;
      const double mine = pair_distance(s, p, poses), fcl = fcl_pair_distance(s, p, poses);
      if (fcl <= 0) {
        ++touching;
        EXPECT_LE(mine, 1e-9) << s.name(p.a) << " " << b;
      } else {
        EXPECT_NEAR(mine, fcl, 1e-7) << s.name(p.a) << " " << b;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_GT(touching, 10);
}

// penetration_depth(): the deepest vertex inside the post or the lamp,
// against every vertex of the part's triangles (no cover pruning), and a
// positive depth is a collision by FCL.
TEST(Clearance, PenetrationDepthIsTheDeepestVertex) {
  const Robot& r = iiwa7();
  const CollisionScene s = make_scene(r, builtin_collision_model(r, 0.02), three_obstacles(0.0));
  std::mt19937_64 rng(8);
  int inside = 0;
  for (int t = 0; t < 300; ++t) {
    const PartPoses poses = part_poses(s, test::random_q_within(r, rng));
    for (const CheckedPair& p : s.pairs) {
      const ScenePart &A = s.parts[p.a], &B = s.parts[p.b];
      if (B.name != "post" && B.name != "lamp") continue;
      const CollisionShape& sh = B.shapes[0];
      double brute = 0;
      for (const Triangle3& tri : A.cover_triangles)
        for (const Vec3& v : tri) {
          const Vec3 x = sh.offset.R.transpose() * (poses.body[A.body].R * v + poses.body[A.body].p - sh.offset.p);
          const double d = sh.kind == CollisionShape::Kind::Sphere
                               ? sh.radius - x.norm()
                               : std::min(sh.radius - std::hypot(x.x(), x.y()), 0.5 * sh.length - std::abs(x.z()));
          brute = std::max(brute, d);
        }
      const double depth = penetration_depth(s, p, poses);
      EXPECT_NEAR(depth, brute, 1e-12) << A.name << " " << B.name;
      if (depth > 1e-6) {
        ++inside;
        EXPECT_TRUE(pair_collides(s, p, poses)) << A.name << " " << B.name;
      }
    }
  }
  EXPECT_GT(inside, 20);
}

// in_collision() (sphere-cover rejects, the hint, then FCL) gives FCL's
// answer: random joint vectors, with and without padding.
TEST(Clearance, InCollisionIsFclsAnswer) {
  const Robot& r = iiwa7();
  for (double pad : {0.0, 0.01}) {
    Environment env = three_obstacles(0.0);
    env.padding_m = pad;
    const CollisionScene s = make_scene(r, builtin_collision_model(r, 0.02), env);
    std::mt19937_64 rng(42);
    int hits = 0, n = 0, hint = -1;
    for (int t = 0; t < (pad > 0 ? 200 : 1500); ++t, ++n) {
      const Joints q = test::random_q_within(r, rng);
      int pa = -1, pb = -1;
      const bool fast = in_collision(s, q, &pa, &hint), ref = fcl_in_collision(s, q, &pb);
      EXPECT_EQ(fast, ref) << "t " << t << " pad " << pad;
      hits += ref;
      if (fast && ref) {
        // Both name a pair that collides (perhaps not the same one).
        EXPECT_TRUE(pad > 0 ? pair_distance(s, s.pairs[pa], part_poses(s, q)) <= pad : pair_collides(s, s.pairs[pa], part_poses(s, q)));
      }
    }
    EXPECT_GT(hits, n / 10) << pad;
    EXPECT_LT(hits, n - n / 10) << pad;
  }
}

// pair_within(gap) of the arm's own link pairs (the sphere trees and the
// closed-form triangle test) is FCL's exact distance d compared with gap:
// gaps 0, 2 cm and 10 cm, and d ± 1e-6 m (the answer flips there), on the
// built-in model and, where present, the URDF's collision meshes. Pairs
// within 1e-9 m of a gap are skipped (FCL's rounding against ours).
TEST(Clearance, PairWithinIsFclsDistanceAgainstTheGap) {
  const Robot& r = iiwa7();
  std::vector<CollisionModel> models{builtin_collision_model(r, 0.02)};
  const std::string urdf = test::shared_urdf("iiwa7");
  if (!urdf.empty()) models.push_back(urdf_collision_model(urdf, r));
  else std::printf("[pair_within] ../shared/robots/iiwa7 missing: built-in model only\n");
  for (const CollisionModel& m : models) {
    const CollisionScene s = make_scene(r, m, three_obstacles(0.0));
    std::mt19937_64 rng(21);
    int within = 0, apart = 0, touching = 0;
    for (int t = 0; t < 60; ++t) {
      const PartPoses at_q = part_poses(s, test::random_q_within(r, rng));
      for (const CheckedPair& p : s.pairs) {
        if (s.parts[p.b].body < 0) continue;  // link pairs
        // The arm within its limits hardly touches itself: from t = 40 on, b
        // is moved onto a's frame (up to 0.3 m off), where they overlap or
        // nearly so.
        PartPoses poses = at_q;
        if (t >= 40) {
          std::normal_distribution<double> n;
          poses.body[s.parts[p.b].body].p = at_q.body[s.parts[p.a].body].p + Vec3(n(rng), n(rng), n(rng)).normalized() * 0.015 * (t - 40);
        }
        const double d = fcl_pair_distance(s, p, poses);
        std::vector<double> gaps{0.0, 0.02, 0.1};
        if (d > 2e-6) gaps.insert(gaps.end(), {d - 1e-6, d + 1e-6});
        touching += d <= 0;
        for (double gap : gaps) {
          if (std::abs(d - gap) < 1e-9 || (gap == 0 && d <= 0 && d > -1e-9)) continue;
          const bool expect = d <= gap;
          EXPECT_EQ(pair_within(s, p, poses, gap), expect) << m.source << " " << s.name(p.a) << "-" << s.name(p.b) << " d " << d << " gap " << gap;
          (expect ? within : apart) += 1;
        }
      }
    }
    std::printf("[pair_within] %s: %d within, %d apart, %d pairs touching\n", m.source.c_str(), within, apart, touching);
    EXPECT_GT(within, 200) << m.source;
    EXPECT_GT(apart, 500) << m.source;
    EXPECT_GT(touching, 3) << m.source;
  }
}

// A sphere on the elbow circle: with the arm reduced to a ball of radius ρ
// at the elbow E (body 3's origin), the ball touches an obstacle sphere of
// radius R centred on E(ψc) exactly where 2 r_e sin(|ψ − ψc| / 2) = R + ρ,
// r_e the elbow circle's radius: the blocked arc is ψc ± 2 asin((R + ρ) / (2 r_e)).
TEST(FreeArcs, SphereOnTheElbowCircleBlocksTheArcByHand) {
  const Robot& r = iiwa7();
  CollisionModel model;
  for (int k = 0; k < 9; ++k) model.bodies[k].name = k < 8 ? "link_" + std::to_string(k) : "tool";
  CollisionShape ball;
  ball.kind = CollisionShape::Kind::Sphere;
  ball.radius = 0.03;
  finish_shape(ball);
  model.bodies[3].shapes.push_back(ball);
  model.bodies[3].body = 3;
  Joints q0;
  q0 << 0.3, 0.7, -0.2, -1.4, 0.4, 0.9, 0.1;
  const Pose flange = flange_pose(r, q0);
  const SwivelForms forms = swivel_forms(r, flange);
  ASSERT_EQ(forms.reach, Reach::Ok);
  const int gc = gc_of(q0);
  const double psi_c = swivel_state(r, q0).psi;
  const Vec3 E = fk(r, q0).elbow;
  const Vec3 C = forms.shoulder + forms.u_sw * forms.u_sw.dot(E - forms.shoulder);
  const double re = (E - C).norm();
  for (double R : {0.05, 0.12}) {
    Environment env;
    env.self_collision = false;
    Obstacle o;
    o.name = "ball";
    o.shape = Obstacle::Shape::Sphere;
    o.radius_m = R;
    o.pose.p = E;
    env.obstacles.push_back(o);
    const CollisionScene s = make_scene(r, model, env);
    ASSERT_EQ(s.pairs.size(), 1u);
    const double half = 2 * std::asin((R + ball.radius) / (2 * re));
    const CollisionArcs arcs = configuration_free_arcs(s, forms, full_circle(), gc);
    ASSERT_EQ(arcs.collisions.size(), 1u);
    const BlockedArc& b = arcs.collisions[0];
    EXPECT_NEAR(b.psi.lo, psi_c - half, 1e-4) << R;
    EXPECT_NEAR(b.psi.hi, psi_c + half, 1e-4) << R;
    // Sound: the reported ends lie outside the true blocked arc.
    EXPECT_LE(b.psi.lo, psi_c - half + 1e-9);
    EXPECT_GE(b.psi.hi, psi_c + half - 1e-9);
    EXPECT_EQ(b.a, "link_3");
    EXPECT_EQ(b.b, "ball");
    EXPECT_NEAR(measure(arcs.free), 2 * kPi - 2 * half, 2e-4);
  }
}

// Self-collision of two robot parts made of primitives only (a ball on the
// base, a ball on the elbow): the certified arcs against FCL's sampling.
TEST(FreeArcs, PrimitiveLinkPairsAgainstSampling) {
  const Robot& r = iiwa7();
  CollisionModel model;
  for (int k = 0; k < 9; ++k) model.bodies[k].name = k < 8 ? "link_" + std::to_string(k) : "tool";
  auto ball = [](double radius, const Vec3& at) {
    CollisionShape b;
    b.kind = CollisionShape::Kind::Sphere;
    b.radius = radius;
    b.offset.p = at;
    finish_shape(b);
    return b;
  };
  model.bodies[0].shapes.push_back(ball(0.2, Vec3(0.35, 0.0, 0.35)));
  model.bodies[4].shapes.push_back(ball(0.06, Vec3::Zero()));
  for (int k : {0, 4}) model.bodies[k].body = k;
  Environment env;  // self-collision only
  const CollisionScene s = make_scene(r, model, env);
  ASSERT_EQ(s.pairs.size(), 1u);
  std::mt19937_64 rng(4);
  int blocked = 0;
  long samples = 0;
  for (int pose = 0; pose < 40; ++pose) {
    const Joints q0 = test::random_q_within(r, rng, 0.1);
    const SwivelForms f = swivel_forms(r, flange_pose(r, q0));
    if (f.reach != Reach::Ok) continue;
    const int gc = gc_of(q0);
    const CollisionArcs a = configuration_free_arcs(s, f, full_circle(), gc);
    blocked += !a.collisions.empty();
    for (double psi = -kPi; psi < kPi; psi += 0.25 * kPi / 180) {
      const IkSolution sol = joints_at(r, f, psi, gc);
      if (sol.singular) continue;
      ++samples;
      if (contains(a.free, psi)) {
        EXPECT_FALSE(fcl_in_collision(s, sol.q)) << "pose " << pose << " psi " << psi;
      }
    }
  }
  EXPECT_GT(blocked, 3);
  EXPECT_GT(samples, 10000);
}

// Obstacles never meet link 0; allowed contacts are not checked.
TEST(FreeArcs, LinkZeroAndAllowedContacts) {
  const Robot& r = iiwa7();
  Environment env;
  env.self_collision = false;
  env.floor_z_m = 0.05;  // cuts through the base (link 0): ignored
  const CollisionModel model = builtin_collision_model(r, 0.02);
  Joints q0;
  q0 << 0.3, 0.7, -0.2, -1.4, 0.4, 0.9, 0.1;
  const SwivelForms forms = swivel_forms(r, flange_pose(r, q0));
  {
    const CollisionScene s = make_scene(r, model, env);
    const CollisionArcs a = configuration_free_arcs(s, forms, full_circle(), gc_of(q0));
    EXPECT_NEAR(measure(a.free), 2 * kPi, 1e-12);
  }
  // A box around the flange blocks everything, unless link_7 and link_6 may touch it.
  Obstacle o;
  o.name = "jig";
  o.shape = Obstacle::Shape::Box;
  o.size_m = Vec3(0.02, 0.02, 0.02);
  o.pose.p = flange_pose(r, q0).p;
  env.obstacles.push_back(o);
  {
    const CollisionScene s = make_scene(r, model, env);
    const CollisionArcs a = configuration_free_arcs(s, forms, full_circle(), gc_of(q0));
    EXPECT_TRUE(a.free.empty());
    ASSERT_FALSE(a.collisions.empty());
    EXPECT_EQ(a.collisions[0].a, "link_7");
    EXPECT_EQ(a.collisions[0].b, "jig");
  }
  env.allowed_contacts = {{"link_7", "jig"}, {"jig", "link_6"}};
  {
    const CollisionScene s = make_scene(r, model, env);
    const CollisionArcs a = configuration_free_arcs(s, forms, full_circle(), gc_of(q0));
    EXPECT_NEAR(measure(a.free), 2 * kPi, 1e-12);
  }
}

// ---- dense sampling -------------------------------------------------------

struct SamplingStats {
  long samples = 0, unsound = 0, boundaries = 0, unmatched = 0;
  double max_error = 0;
  size_t queries = 0;
};

// True boundary next to a reported free end `end` (free side `inside`):
// the first colliding 0.01°-sample within 1° beyond it, bisected against
// `end` with FCL collision tests to 1e-7 rad.
void check_boundary(const CollisionScene& s, const SwivelForms& f, int gc, double end, double dir, double fine_deg, SamplingStats& st) {
  const double step = fine_deg * kPi / 180;
  auto hit = [&](double psi) { return fcl_in_collision(s, joints_at(s.robot, f, psi, gc).q); };
  ++st.boundaries;
  double first = std::nan("");
  for (double t = step * 0.5; t <= kPi / 180; t += step) {
    ++st.samples;
    if (hit(end + dir * t)) {
      first = end + dir * t;
      break;
    }
  }
  if (std::isnan(first)) {
    ++st.unmatched;
    return;
  }
  double a = end, b = first;  // a reported free, b colliding
  while (std::abs(b - a) > 1e-7) {
    const double m = 0.5 * (a + b);
    (hit(m) ? b : a) = m;
  }
  if (std::abs(b - end) > 1e-4) {
    std::printf("[collision sampling] boundary error %.3g rad: gc %d, reported free end %.7f (%s side), true boundary %.7f\n",
                std::abs(b - end), gc, end, dir > 0 ? "upper" : "lower", b);
    const PartPoses mid = part_poses(s, joints_at(s.robot, f, 0.5 * (end + b), gc).q);
    for (const auto& p : s.pairs) {
      const double d = pair_distance(s, p, mid);
      if (d < 1e-3) {
        // The same pair with the obstacle as FCL's primitive, and without the containment test.
        CollisionScene prim = s;
        for (auto& sh : prim.parts[p.b].shapes)
          if (sh.primitive) sh.geometry = sh.primitive, sh.primitive = nullptr;
        std::printf("  %s-%s: distance %.3g m (FCL primitive: %.3g m), FCL collide %d\n", s.name(p.a).c_str(), s.name(p.b).c_str(), d,
                    pair_distance(prim, p, mid), int(pair_collides(s, p, mid)));
      }
    }
  }
  st.max_error = std::max(st.max_error, std::abs(b - end));
}

SamplingStats dense_sampling(const CollisionScene& s, int poses, double step_deg, double fine_deg, uint64_t seed) {
  const Robot& r = s.robot;
  std::mt19937_64 rng(seed);
  SamplingStats st;
  int done = 0;
  while (done < poses) {
    const Joints q0 = test::random_q_within(r, rng, 0.1);
    const SwivelForms f = swivel_forms(r, flange_pose(r, q0));
    if (f.reach != Reach::Ok) continue;
    const FeasibleArcs lim = feasible_arcs(r, f);
    const FreeArcs fa = free_arcs(s, f, lim);
    int blocked = 0;
    for (const auto& c : fa.gc) blocked += c.collisions.empty() ? 0 : 1;
    if (blocked == 0) continue;  // poses whose arcs meet an obstacle or the arm itself
    st.queries += fa.distance_queries;
    ++done;
    for (int gc = 0; gc < 8; ++gc) {
      const CollisionArcs& a = fa.gc[gc];
      // Coarse samples over the whole limit arcs: none reported free may collide.
      for (const Interval& iv : a.limits)
        for (double psi = iv.lo; psi <= iv.hi; psi += step_deg * kPi / 180) {
          if (!contains(a.free, psi)) continue;
          ++st.samples;
          if (fcl_in_collision(s, joints_at(r, f, psi, gc).q)) ++st.unsound;
        }
      for (const Interval& iv : a.free) {
        // Fine samples inside the free arc near its ends.
        for (double t = 0; t <= kPi / 180; t += fine_deg * kPi / 180)
          for (double psi : {iv.lo + t, iv.hi - t}) {
            if (!iv.contains(psi)) continue;
            ++st.samples;
            if (fcl_in_collision(s, joints_at(r, f, psi, gc).q)) ++st.unsound;
          }
        for (double psi : {iv.lo, iv.hi}) {
          ++st.samples;
          if (fcl_in_collision(s, joints_at(r, f, psi, gc).q)) ++st.unsound;
        }
        // Ends that are collision boundaries, not limit-arc ends.
        bool lo_is_limit = false, hi_is_limit = false;
        for (const Interval& l : a.limits) {
          lo_is_limit |= std::abs(iv.lo - l.lo) < 1e-12;
          hi_is_limit |= std::abs(iv.hi - l.hi) < 1e-12;
        }
        if (!lo_is_limit) check_boundary(s, f, gc, iv.lo, -1, fine_deg, st);
        if (!hi_is_limit) check_boundary(s, f, gc, iv.hi, +1, fine_deg, st);
      }
    }
  }
  return st;
}

// CI: the built-in model at 20 mm (~6 k triangles: quick distances, also
// under ASan); the long run: the URDF's collision meshes (62 k triangles).
CollisionModel sampling_model(const Robot& r, bool urdf_meshes, std::string& which) {
  const std::string urdf = urdf_meshes ? test::shared_urdf("iiwa7") : "";
  if (!urdf_meshes) {
    which = "built-in model (20 mm)";
    return builtin_collision_model(r, 0.02);
  }
  if (!urdf.empty()) {
    which = "URDF collision meshes";
    return urdf_collision_model(urdf, r);
  }
  which = "built-in model (../shared/robots/iiwa7 missing)";
  return builtin_collision_model(r);
}

TEST(FreeArcs, DenseSamplingFindsNoUnsoundSample) {
  const Robot& r = iiwa7();
  std::string which;
  const bool long_run = std::getenv("SWIVEL_COLLISION_LONG") != nullptr;
  const CollisionScene s = make_scene(r, sampling_model(r, long_run, which), three_obstacles());
  const auto t0 = std::chrono::steady_clock::now();
  const SamplingStats st = long_run ? dense_sampling(s, 50, 0.05, 0.01, 1515) : dense_sampling(s, 8, 0.5, 0.01, 15);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[collision sampling] %s, %s: %ld samples, %ld unsound, %ld boundaries (%ld without a collision within 1 deg), "
              "max boundary error %.3g rad, %zu distance queries, %.1f s\n",
              long_run ? "long" : "short", which.c_str(), st.samples, st.unsound, st.boundaries, st.unmatched, st.max_error, st.queries, secs);
  EXPECT_EQ(st.unsound, 0);
  EXPECT_LE(st.max_error, 1e-4);
  EXPECT_GT(st.boundaries, 8);
}

// ---- CLI --------------------------------------------------------------------

TEST(CollisionCli, BadEnvironmentFileIsOneLineExit2NothingWritten) {
  const std::string path = test::temp_path("bad_env") + ".yaml";
  std::ofstream(path) << "obstacles:\n  - {name: a, sphere: {radius: 0.1}}\n";
  for (const char* cmd : {"arcs", "sweep"}) {
    const auto res = test::run_swivel(std::string(cmd) + " --position 0.5,0,0.5 --rpy 3.1,0,0 --environment " + path);
    EXPECT_EQ(res.code, 2) << cmd;
    EXPECT_TRUE(res.out.empty()) << res.out;
    EXPECT_EQ(test::line_count(res.err), 1) << res.err;
    EXPECT_NE(res.err.find(path + ":2: obstacles[0].sphere.radius: unknown key (allowed: radius_m)"), std::string::npos) << res.err;
  }
  const auto missing = test::run_swivel("arcs --position 0.5,0,0.5 --rpy 3.1,0,0 --environment /nonexistent.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(test::line_count(missing.err), 1) << missing.err;
  std::remove(path.c_str());
}

// `swivel arcs --environment` near a wall: free arcs inside the limit arcs,
// the blocked rest named by its pair; sweep gains collides and clearance_m.
TEST(CollisionCli, ArcsNearAWallPrintFreeArcsAndWhoBlocks) {
  const std::string path = test::temp_path("wall_env") + ".yaml";
  std::ofstream(path) << "floor_z_m: 0\nobstacles:\n  - {name: wall, box: {size_m: [0.04, 1.2, 1.0]}, position_m: [0.62, 0, 0.55], rpy_deg: [0, 0, 10]}\n";
  const std::string pose = " --position 0.45,0.1,0.5 --rpy 3.1,0.2,0 --environment " + path;
  const auto res = test::run_swivel("arcs" + pose + " --json");
  ASSERT_EQ(res.code, 0) << res.err;
  const auto j = nlohmann::json::parse(res.out);
  ASSERT_EQ(j["arcs"].size(), 8u);
  int blocked = 0;
  for (const auto& a : j["arcs"]) {
    IntervalSet lim, fr;
    for (const auto& i : a["intervals"]) lim.push_back({i[0], i[1]});
    for (const auto& i : a["free"]) fr.push_back({i[0], i[1]});
    EXPECT_NEAR(measure(intersect(fr, lim)), measure(fr), 1e-12);
    for (const auto& c : a["collisions"]) {
      ++blocked;
      EXPECT_EQ(c["pair"][1], "wall");
      EXPECT_LT(c["from"].get<double>(), c["to"].get<double>());
    }
    EXPECT_NEAR(measure(fr) + [&] {
      double m = 0;
      for (const auto& c : a["collisions"]) m += c["to"].get<double>() - c["from"].get<double>();
      return m;
    }(), measure(lim), 1e-9);
  }
  EXPECT_GE(blocked, 4);
  EXPECT_TRUE(j.contains("union_free"));
  const auto table = test::run_swivel("arcs" + pose);
  EXPECT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("by link_5 - wall"), std::string::npos) << table.out;
  const auto sweep = test::run_swivel("sweep" + pose + " --samples 8 --gc 4");
  EXPECT_EQ(sweep.code, 0);
  EXPECT_NE(sweep.out.find(",collides,clearance_m\n"), std::string::npos);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace swivel
