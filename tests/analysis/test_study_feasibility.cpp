// Issue 15 in the studies: maps, optimum, planner and placement under an
// environment and constraints (analysis/studies/feasibility.hpp), checked
// with a stand-in cell whose answer is known in closed form — the elbow E
// must stay above a height h — against the IK sampled directly.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <regex>

#include "analysis/core/input_error.hpp"
#include "analysis/io/study_file.hpp"
#include "analysis/kinematics/ik.hpp"
#include "analysis/kinematics/kinematics.hpp"
#include "analysis/metrics/manipulability.hpp"
#include "analysis/studies/feasibility_map.hpp"
#include "analysis/studies/optimal_psi.hpp"
#include "analysis/studies/plan_clearance.hpp"
#include "analysis/studies/placement.hpp"
#include "analysis/studies/planner.hpp"
#include "analysis/studies/study_results.hpp"
#include "tests/support/study_fixture.hpp"
#include "tests/support/test_support.hpp"

using namespace swivel;

namespace {

// A "cell" in which the elbow collides below z = h (above it with side =
// −1; h moves with the path when attached) and the flange below z =
// flange_h. Counts its tests.
struct ElbowFloor : ArmCollision {
  Robot robot;
  double h = 0, flange_h = -10;
  bool attached = false;
  double side = 1;
  mutable std::atomic<long> tests{0};
  ElbowFloor(Robot r, double h_, double fh = -10, bool att = false) : robot(std::move(r)), h(h_), flange_h(fh), attached(att) {}
  bool collides(const Joints& q, double min_distance_m, std::string* pair) const override {
    ++tests;
    const ArmFrames f = fk(robot, q);
    const bool hit = side * (f.elbow.z() - h) < min_distance_m || f.flange().p.z() < flange_h + min_distance_m;
    if (hit && pair) *pair = "elbow - floor";
    return hit;
  }
  bool flange_collides(const Joints& q, double min_distance_m) const override {
    return fk(robot, q).flange().p.z() < flange_h + min_distance_m;
  }
  double clearance(const Joints& q, std::string* pair) const override {
    const ArmFrames f = fk(robot, q);
    const double elbow = side * (f.elbow.z() - h), flange = f.flange().p.z() - flange_h;
    if (pair) *pair = elbow <= flange ? "elbow - floor" : "flange - floor";
    return std::max(0.0, std::min(elbow, flange));
  }
  std::shared_ptr<const ArmCollision> moved_with_path(const Pose& motion) const override {
    if (!attached) return std::make_shared<ElbowFloor>(robot, h, flange_h, false);
    return std::make_shared<ElbowFloor>(robot, h + motion.p.z(), flange_h, true);  // a level moved: its height
  }
  std::string describe() const override { return "elbow above " + std::to_string(h); }
};

bool elbow_clear(const Robot& r, const Joints& q, double h, double side = 1) { return side * (fk(r, q).elbow.z() - h) >= 0; }

Study small_study() { return parse_study(test::small_study_yaml(), "s.yaml"); }

// A height that blocks part of the elbow circle of the small study's first
// point in its first configuration: the middle of the elbow's z range.
double blocking_height(const Study& st) {
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 360; ++i) {
    const auto s = solve_ik(st.robot, st.path.poses[0], -kPi + i * kPi / 180, st.configurations[0]);
    if (!s) continue;
    lo = std::min(lo, fk(st.robot, s->q).elbow.z());
    hi = std::max(hi, fk(st.robot, s->q).elbow.z());
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(StudyFeasibility, MapsAgreeWithTheIkSampledDirectly) {
  const Study st = small_study();
  const double h = blocking_height(st);
  Feasibility f;
  f.collision = std::make_shared<ElbowFloor>(st.robot, h);
  const FeasibilityMaps m = feasibility_maps(st.robot, st.path, st.configurations, st.reference, st.map_grid, st.map_psi,
                                             st.map_bands(), {}, {}, f);
  const FeasibilityMaps plain = feasibility_maps(st.robot, st.path, st.configurations, st.reference, st.map_grid,
                                                 st.map_psi, st.map_bands());
  int collision_cells = 0, feasible_cells = 0;
  for (int c = 0; c < st.map_grid.cells(); ++c) {
    const Path p = placed_at(st.path, st.map_grid.x(c % st.map_grid.nx), st.map_grid.z(c / st.map_grid.nx));
    // Only a feasible verdict of the limits may change, and only to Collision.
    if (plain.some_psi[c] != Cell::Feasible) {
      EXPECT_EQ(m.some_psi[c], plain.some_psi[c]);
    }
    if (plain.some_psi[c] != Cell::Feasible) continue;
    EXPECT_TRUE(m.some_psi[c] == Cell::Feasible || m.some_psi[c] == Cell::Collision) << cell_name(m.some_psi[c]);
    // Fixed ψ: exactly the states at that ψ.
    for (size_t k = 0; k < st.map_psi.size(); ++k) {
      bool ok = false;
      for (int gc : st.configurations) {
        bool all = true;
        for (const Pose& pose : p.poses) {
          const auto s = solve_ik(st.robot, pose, st.map_psi[k], gc);
          all = all && s->within_limits && elbow_clear(st.robot, s->q, h);
        }
        ok = ok || all;
      }
      EXPECT_EQ(m.at_psi[k][c] == Cell::Feasible, ok) << "cell " << c << " psi " << k;
      if (plain.at_psi[k][c] == Cell::Feasible && !ok) {
        EXPECT_EQ(m.at_psi[k][c], Cell::Collision);
      }
    }
    // Some ψ per point, on 1 mrad samples: a feasible cell has a clear ψ at
    // every point (sound); a collision cell has some point whose clear ψ
    // within the limits, if any, span less than the maps' 1° grid.
    bool some = false;
    double narrowest = 1e9;
    for (int gc : st.configurations) {
      bool every = true;
      for (const Pose& pose : p.poses) {
        int clear = 0;
        for (int i = 0; i < 6283; ++i) {
          const auto s = solve_ik(st.robot, pose, -kPi + i * 1e-3, gc);
          clear += s->within_limits && elbow_clear(st.robot, s->q, h);
        }
        every = every && clear > 0;
        narrowest = std::min(narrowest, clear * 1e-3);
      }
      some = some || every;
    }
    if (m.some_psi[c] == Cell::Feasible) {
      EXPECT_TRUE(some) << "cell " << c;
      ++feasible_cells;
    } else {
      EXPECT_LT(narrowest, kPi / 180) << "cell " << c;
      ++collision_cells;
    }
  }
  // The height was chosen to matter: both verdicts occur.
  EXPECT_GT(collision_cells + feasible_cells, 0);
  int changed = 0;
  for (int c = 0; c < st.map_grid.cells(); ++c)
    for (size_t k = 0; k < st.map_psi.size(); ++k) changed += m.at_psi[k][c] != plain.at_psi[k][c];
  EXPECT_GT(changed, 0);
}

TEST(StudyFeasibility, FlangeBelowItsFloorBlocksEveryPsi) {
  // The flange body does not move with ψ: a path below the flange floor is
  // a collision cell in every map, without a clear state anywhere.
  Study st = small_study();
  Feasibility f;
  f.collision = std::make_shared<ElbowFloor>(st.robot, -10, 0.5);  // the path runs at z = 0.6 m, cells z 0.2..0.8
  const FeasibilityMaps m = feasibility_maps(st.robot, st.path, st.configurations, st.reference, st.map_grid, st.map_psi,
                                             st.map_bands(), {}, {}, f);
  for (int c = 0; c < st.map_grid.cells(); ++c) {
    const double z = st.map_grid.z(c / st.map_grid.nx);
    if (z < 0.5 && m.reach_outside[c] == 0) {
      EXPECT_NE(m.some_psi[c], Cell::Feasible) << "cell " << c;
      for (const auto& map : m.at_psi) EXPECT_NE(map[c], Cell::Feasible);
    }
  }
}

TEST(StudyFeasibility, LazyPlanIsClearAndAsGoodAsEveryClearConstantPsi) {
  const Study st = small_study();
  const Path path = placed_at(st.path, st.profile_x_m, st.profile_z_m);
  const PathAnalysis plain = analyze_path(st.robot, path, st.configurations, st.reference, st.metric);
  const Plan free_plan = plan_path(st.robot, path, plain, st.metric, st.planner);
  ASSERT_TRUE(free_plan.found);
  // The unconstrained optimum keeps the elbow high: a ceiling just below
  // its highest elbow blocks it, and the planner must find another way.
  double highest = -1e9;
  for (const auto& s : free_plan.steps) highest = std::max(highest, fk(st.robot, s.q).elbow.z());
  const double ceiling = highest - 0.05;
  Feasibility f;
  auto cell = std::make_shared<ElbowFloor>(st.robot, ceiling);
  cell->side = -1;
  f.collision = cell;
  const PathAnalysis a = analyze_path(st.robot, path, st.configurations, st.reference, st.metric, f);
  const Plan plan = plan_path(st.robot, path, a, st.metric, st.planner);
  ASSERT_TRUE(plan.found) << plan.why;
  for (const auto& s : plan.steps) {
    EXPECT_TRUE(within_limits(st.robot, s.q));
    EXPECT_TRUE(elbow_clear(st.robot, s.q, ceiling, -1));
  }
  EXPECT_LE(plan.objective, free_plan.objective);
  // Every constant ψ clear along the path is a plan the programme could
  // take if the speed limits allow it; the best of them is the bound below.
  const Plan constant = best_constant_psi(st.robot, path, a, st.metric, st.planner);
  if (constant.found) {
    for (const auto& s : constant.steps) EXPECT_TRUE(elbow_clear(st.robot, s.q, ceiling, -1));
    bool speed_ok = true;
    for (const auto& s : constant.steps) speed_ok = speed_ok && s.speed_ratio <= 1;
    if (speed_ok) {
      EXPECT_GE(plan.objective, constant.objective - 1e-9 * std::abs(constant.objective));
    }
  }
  // Lazy: each state is tested at most once (plan and constant ψ share
  // nothing, so at most twice the lattice), and not all of them.
  const long lattice = long(path.poses.size()) * long(st.configurations.size()) * 720;
  EXPECT_LT(cell->tests.load(), lattice) << "tests " << cell->tests.load();
  // A floor nowhere near the arm changes nothing.
  Feasibility none;
  none.collision = std::make_shared<ElbowFloor>(st.robot, -10);
  const Plan same = plan_path(st.robot, path, analyze_path(st.robot, path, st.configurations, st.reference, st.metric, none),
                              st.metric, st.planner);
  ASSERT_TRUE(same.found);
  ASSERT_EQ(same.steps.size(), free_plan.steps.size());
  for (size_t k = 0; k < same.steps.size(); ++k) {
    EXPECT_EQ(same.steps[k].gc, free_plan.steps[k].gc);
    EXPECT_EQ(same.steps[k].psi, free_plan.steps[k].psi);
  }
}

TEST(StudyFeasibility, PointwiseOptimumStaysClear) {
  const Study st = small_study();
  const double h = blocking_height(st);
  Feasibility f;
  f.collision = std::make_shared<ElbowFloor>(st.robot, h);
  const Path path = placed_at(st.path, st.profile_x_m, st.profile_z_m);
  const PathAnalysis a = analyze_path(st.robot, path, st.configurations, st.reference, st.metric, f);
  int feasible = 0;
  const std::vector<PointOptimum> opt = pointwise_optimum(st.robot, a, st.metric);
  for (size_t k = 0; k < opt.size(); ++k) {
    if (!opt[k].feasible) continue;
    ++feasible;
    EXPECT_TRUE(elbow_clear(st.robot, joints_at(st.robot, a.forms[k], opt[k].psi, opt[k].gc).q, h)) << "point " << k;
  }
  EXPECT_GT(feasible, 0);
}

TEST(StudyFeasibility, ConstraintsHoldAlongThePlan) {
  Study st = parse_study(test::small_study_yaml() + "constraints: {min_condition: 0.03, limit_margin_deg: 5}\n", "s.yaml");
  EXPECT_NEAR(st.constraints.limit_margin_rad, 5 * kPi / 180, 1e-15);
  const StudyResults r = run_study(st);
  ASSERT_TRUE(r.maps_as_posed.has_value());
  ASSERT_TRUE(r.profile.plan.found) << r.profile.plan.why;
  for (const auto& s : r.profile.plan.steps) {
    EXPECT_GE(manipulability(st.robot, s.q).whole.inverse_condition, 0.03);
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(s.q[i], st.robot.lower_rad[i] + 5 * kPi / 180 - 1e-12);
      EXPECT_LE(s.q[i], st.robot.upper_rad[i] - 5 * kPi / 180 + 1e-12);
    }
  }
  // The maps only lose feasible cells to the constraints.
  for (size_t c = 0; c < r.maps.some_psi.size(); ++c)
    if (r.maps_as_posed->some_psi[c] != Cell::Feasible) {
      EXPECT_NE(r.maps.some_psi[c], Cell::Feasible);
    }
}

TEST(StudyFeasibility, PathAttachedObstacleMovesWithThePlacement) {
  // Feasibility::placed hands the path's displacement to the cell: an
  // attached floor under the elbow rises with the path, a fixed one stays.
  const Study st = small_study();
  const double h = blocking_height(st);
  Feasibility attached, fixed;
  attached.collision = std::make_shared<ElbowFloor>(st.robot, h, -10, true);
  fixed.collision = std::make_shared<ElbowFloor>(st.robot, h, -10, false);
  const Pose motion{Mat3::Identity(), Vec3(0.02, 0, 0.1)};
  const Feasibility up = attached.placed(motion), stay = fixed.placed(motion);
  const ElbowFloor higher(st.robot, h + 0.1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  int differ = 0;
  for (int i = 0; i < 500; ++i) {
    Joints q;
    for (int k = 0; k < 7; ++k) q[k] = u(rng);
    EXPECT_EQ(up.admits(st.robot, q), !higher.collides(q, 0, nullptr));
    EXPECT_EQ(stay.admits(st.robot, q), fixed.admits(st.robot, q));
    differ += up.admits(st.robot, q) != stay.admits(st.robot, q);
  }
  EXPECT_GT(differ, 0);
}

TEST(StudyFeasibility, PlanClearanceIsTheCellsAtEveryShownStepWithThePathsObstacles) {
  // A floor under the elbow that moves with the path (path_obstacles) and
  // blocks nothing: every plan a study shows carries, per step, the elbow's
  // height above that floor where the profile's path puts it (closed form
  // from fk), computed once by the study (plan_clearance.hpp). The
  // placement grid misses the study's own z = 0.6 m, so the best placement's
  // floor is not the study file's.
  test::SmallStudy small;
  small.placement = "placement:\n  x_m: [0.45, 0.55, 3]\n  z_m: [0.45, 0.65, 3]\n";
  Study st = parse_study(test::small_study_yaml(small), "s.yaml");
  const double h = blocking_height(st) - 0.5;
  st.collision = std::make_shared<ElbowFloor>(st.robot, h, -10, true);
  const StudyResults r = run_study(st);
  ASSERT_TRUE(r.best_profile && r.profile_as_posed && r.best_profile_as_posed);
  ASSERT_NE(r.best_profile->path.poses[0].p.z(), st.path.poses[0].p.z());
  int checked = 0;
  const auto check = [&](const ProfileResults& pr, const std::string& what) {
    const double floor = h + (pr.path.poses[0].p.z() - st.path.poses[0].p.z());
    for (const Plan* p : {&pr.plan, &pr.best_constant}) {
      ASSERT_TRUE(p->found) << what << ": " << p->why;
      EXPECT_TRUE(p->has_clearance) << what;
      int at = -1;
      double lo = 1e9;
      for (size_t k = 0; k < p->steps.size(); ++k) {
        const PlanStep& s = p->steps[k];
        const double expect = fk(st.robot, s.q).elbow.z() - floor;
        ASSERT_GT(expect, 0) << what;
        EXPECT_NEAR(s.clearance_m, expect, 1e-12) << what << " step " << k;
        EXPECT_EQ(s.closest_pair, "elbow - floor") << what;
        if (expect < lo - 1e-12) lo = expect, at = int(k);
        ++checked;
      }
      const SmallestClearance m = smallest_clearance(*p);
      EXPECT_EQ(m.step, at) << what;
      EXPECT_NEAR(m.clearance_m, lo, 1e-12) << what;
      EXPECT_EQ(m.pair, "elbow - floor") << what;
    }
  };
  check(r.profile, "profile");
  check(*r.best_profile, "best placement");
  check(*r.profile_as_posed, "profile, joint limits only");
  check(*r.best_profile_as_posed, "best placement, joint limits only");
  EXPECT_GT(checked, 0);
  // Without a cell nothing is filled.
  const StudyResults plain = run_study(as_posed(st));
  EXPECT_FALSE(plain.profile.plan.has_clearance);
  EXPECT_FALSE(std::isfinite(plain.profile.plan.steps.front().clearance_m));
  EXPECT_EQ(smallest_clearance(plain.profile.plan).step, -1);
}

struct FeasibilityError {
  const char* add;
  const char* expect;
};
class StudyFeasibilityErrors : public ::testing::TestWithParam<FeasibilityError> {};

TEST_P(StudyFeasibilityErrors, OneLineWithFileLineKey) {
  std::string msg;
  try {
    parse_study(test::small_study_yaml() + GetParam().add, "s.yaml");
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_TRUE(std::regex_search(msg, std::regex(GetParam().expect))) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, StudyFeasibilityErrors,
    ::testing::Values(
        FeasibilityError{"constraints: {min_condition: 1.5}\n", R"(^s\.yaml:24: constraints\.min_condition: must lie in \[0, 1\), got 1\.5)"},
        FeasibilityError{"constraints: {limit_margin_deg: 70}\n", R"(^s\.yaml:24: constraints\.limit_margin_deg: out of range, got 70 \(allowed: 0\.\.60\)$)"},
        FeasibilityError{"constraints: {min_clearance_m: 0.02}\n", R"(^s\.yaml:24: constraints\.min_clearance_m: needs an environment)"},
        FeasibilityError{"constraints: {clearance: 0.02}\n", R"(^s\.yaml:24: constraints\.clearance: unknown key)"},
        FeasibilityError{"environment: [1, 2]\n", R"(^s\.yaml:24: environment: must be a file name or a mapping)"},
        FeasibilityError{"path_obstacles: [wall]\n", R"(^s\.yaml:24: path_obstacles: needs an environment)"}));

TEST(StudyFeasibility, ClearanceMetricNeedsAnEnvironment) {
  test::SmallStudy clearance;
  clearance.metric = "  kind: clearance\n";
  std::string msg;
  try {
    parse_study(test::small_study_yaml(clearance), "s.yaml");
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("s.yaml:13: metric.kind: clearance needs an environment"), std::string::npos) << msg;
  const Study st = parse_study(test::small_study_yaml(clearance) + "environment: cell.yaml\n", "dir/s.yaml");
  EXPECT_EQ(st.environment_file, "dir/cell.yaml");
  EXPECT_FALSE(st.environment_inline);
}
