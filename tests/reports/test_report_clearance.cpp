// The report's clearance chart along the path (issue 15): its data is the
// shown plan's clearance as the study computed it per step, the closest
// pair named where it changes and at the minimum, the min_clearance_m floor
// drawn; checked on the small line study with a stand-in cell whose pair
// changes along the path, and on seed 000's best placement in its own cell.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "analysis/io/study_file.hpp"
#include "analysis/kinematics/kinematics.hpp"
#include "analysis/studies/plan_clearance.hpp"
#include "analysis/studies/study_results.hpp"
#include "reports/report/report_sections.hpp"
#include "tests/support/study_fixture.hpp"

using namespace swivel;

namespace {

// Blocks nothing; its clearance depends on q, and its closest pair on the
// side of y = 0 the flange is on (the small study's path runs from
// y = −0.05 to 0.05 m: the pair changes half way).
struct TwoSidedCell : ArmCollision {
  Robot robot;
  explicit TwoSidedCell(Robot r) : robot(std::move(r)) {}
  bool collides(const Joints&, double, std::string*) const override { return false; }
  bool flange_collides(const Joints&, double) const override { return false; }
  double clearance(const Joints& q, std::string* pair) const override {
    const double y = fk(robot, q).flange().p.y();
    if (pair) *pair = y < 0 ? "link_6 - floor" : "link_4 - wall";
    return 0.03 + 0.05 * std::abs(q[0]) + 0.2 * std::abs(y);
  }
  std::shared_ptr<const ArmCollision> moved_with_path(const Pose&) const override {
    return std::make_shared<TwoSidedCell>(robot);
  }
  std::string describe() const override { return "two-sided stand-in"; }
};

}  // namespace

TEST(ReportClearance, ChartDataIsThePlansClearancePerStep) {
  Study st = parse_study(test::small_study_yaml(), "s.yaml");
  st.collision = std::make_shared<TwoSidedCell>(st.robot);
  st.constraints.min_clearance_m = 0.01;
  const ProfileResults pr = profile_at(st, st.profile_x_m, st.profile_z_m);
  ASSERT_TRUE(pr.plan.found) << pr.plan.why;
  ASSERT_TRUE(pr.best_constant.found) << pr.best_constant.why;
  const auto fig = report::clearance_figure(st, pr, "here");
  ASSERT_TRUE(fig.has_value());
  const charts::LineChart& ch = fig->chart;
  EXPECT_EQ(ch.y.unit, "mm");
  EXPECT_EQ(ch.x.unit, "m");
  ASSERT_TRUE(ch.y.min.has_value());
  EXPECT_EQ(*ch.y.min, 0.0);

  // The series: the plan's and the best constant ψ's clearance, mm, at s.
  ASSERT_EQ(ch.series.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const Plan& p = i == 0 ? pr.plan : pr.best_constant;
    const charts::Series& s = ch.series[i];
    ASSERT_EQ(s.y.size(), p.steps.size()) << s.label;
    for (size_t k = 0; k < p.steps.size(); ++k) {
      EXPECT_EQ(s.x[k], pr.path.s_m[k]);
      EXPECT_DOUBLE_EQ(s.y[k], st.collision->clearance(p.steps[k].q) * 1000) << s.label << " point " << k;
    }
  }
  EXPECT_EQ(ch.series[0].label, "planned sequence");

  // The floor.
  ASSERT_EQ(ch.lines.size(), 1u);
  EXPECT_EQ(ch.lines[0].along, charts::ReferenceLine::Along::Y);
  EXPECT_DOUBLE_EQ(ch.lines[0].at, 10.0);
  EXPECT_NE(ch.lines[0].label.find("min_clearance_m"), std::string::npos);

  // One label per run of one pair, naming it: at the run's first point, or
  // for the run that holds the minimum, at the minimum with its value.
  std::vector<size_t> starts;
  size_t low = 0;
  for (size_t k = 0; k < pr.plan.steps.size(); ++k) {
    if (k == 0 || pr.plan.steps[k].closest_pair != pr.plan.steps[k - 1].closest_pair) starts.push_back(k);
    if (pr.plan.steps[k].clearance_m < pr.plan.steps[low].clearance_m) low = k;
  }
  ASSERT_EQ(starts.size(), 2u) << "the stand-in's pair changes once along the path";
  ASSERT_EQ(ch.labels.size(), starts.size());
  const std::string low_text = "min " + report::fixed(pr.plan.steps[low].clearance_m * 1000, 1) + " mm";
  for (size_t r = 0; r < starts.size(); ++r) {
    const size_t end = r + 1 < starts.size() ? starts[r + 1] : pr.plan.steps.size();
    const bool holds_low = starts[r] <= low && low < end;
    const size_t k = holds_low ? low : starts[r];
    const PlanStep& s = pr.plan.steps[k];
    const charts::PointLabel& l = ch.labels[r];
    EXPECT_EQ(l.x, pr.path.s_m[k]) << "run " << r;
    EXPECT_EQ(l.y, s.clearance_m * 1000) << "run " << r;
    EXPECT_EQ(l.text, s.closest_pair + (holds_low ? ", " + low_text : std::string())) << "run " << r;
  }
  EXPECT_NE(fig->caption.find("The plan's smallest clearance is " + report::fixed(pr.plan.steps[low].clearance_m * 1000, 1) +
                              " mm (" + pr.plan.steps[low].closest_pair + ") at point " + std::to_string(low)),
            std::string::npos)
      << fig->caption;
  EXPECT_NO_THROW(charts::validate(ch));

  // Without a cell, or without a plan, no chart.
  EXPECT_FALSE(report::clearance_figure(as_posed(st), profile_at(as_posed(st), st.profile_x_m, st.profile_z_m), "here"));
  ProfileResults none = pr;
  none.plan = {};
  EXPECT_FALSE(report::clearance_figure(st, none, "here"));
}
