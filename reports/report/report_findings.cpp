// The findings page: the seeds' claims that the studies can test, marked
// holds / does not hold with the numbers, all computed here from the
// results (nothing typed in).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "reports/report/report_sections.hpp"

namespace swivel::report {

namespace {

int count(const std::vector<Cell>& m, Cell c) { return int(std::count(m.begin(), m.end(), c)); }

struct Range {
  double lo = 1e300, hi = -1e300;
  int n = 0;
  double far_from_180 = 0;  // the largest distance of a value from 180° on the circle
  void add(double v) {
    lo = std::min(lo, v), hi = std::max(hi, v), ++n;
    far_from_180 = std::max(far_from_180, std::abs(wrap_angle((v - 180) / kDeg)) * kDeg);
  }
};

Range optimum_range_deg(const Study& st, const ProfileResults& pr, double extra_shift_deg = 0) {
  Range r;
  for (const auto& o : pr.optimum)
    if (o.feasible) {
      double d = st.to_study_psi(o.psi) * kDeg + extra_shift_deg;
      if (extra_shift_deg != 0) d = std::fmod(d + 360.0, 360.0);
      r.add(d);
    }
  return r;
}

std::string range_text(const Range& r) {
  return r.n ? fixed(r.lo, 1) + "° … " + fixed(r.hi, 1) + "°" : std::string("no feasible point");
}

bool is_stiffness(const Metric& m) { return m.kind == MetricKind::KXX || m.kind == MetricKind::KU; }

std::string metric_text(const Metric& m, double v) {
  return fixed(metric_display(m, v), is_stiffness(m) ? 1 : 4) + (metric_display_unit(m).empty() ? "" : " " + metric_display_unit(m));
}

void seed000_findings(const StudyRun& run, std::vector<Finding>& out) {
  const Study& st = run.study;
  // The seeds' claims as the seeds posed them: joint limits only, also
  // where the study adds a cell or constraints (the maps with them are in
  // the study's section).
  const StudyResults& res = run.results;
  const FeasibilityMaps& maps = res.maps_as_posed ? *res.maps_as_posed : res.maps;
  const ProfileResults& profile = res.profile_as_posed ? *res.profile_as_posed : res.profile;
  const ProfileResults* best = res.best_profile_as_posed ? &*res.best_profile_as_posed
                               : res.best_profile      ? &*res.best_profile
                                                       : nullptr;
  const int reachable = int(maps.some_psi.size()) - count(maps.some_psi, Cell::OutsideWorkspace);
  for (size_t b = 0; b < maps.band.size(); ++b) {
    const int f = count(maps.band[b], Cell::Feasible);
    const std::string band = fixed(st.map_bands_study[b].lo * kDeg, 0) + "° < ψ < " + fixed(st.map_bands_study[b].hi * kDeg, 0) + "°";
    out.push_back({"Seed 000 §5.2.3 (" + st.name + ")", "For " + band + " every point of the map is feasible.",
                   f == reachable ? Verdict::Holds : Verdict::DoesNotHold,
                   std::to_string(f) + " of " + std::to_string(reachable) + " reachable cells are feasible for every ψ of " +
                       band + " (" + std::to_string(count(maps.some_psi, Cell::Feasible)) +
                       " cells are feasible when ψ may change along the path, " +
                       std::to_string(count(maps.constant_psi, Cell::Feasible)) + " for one constant ψ)."});
  }
  // Symmetry: pairs ±ψ of the study's map ψ.
  {
    std::map<long, std::pair<int, int>> pairs;  // |ψ| in 0.001° → (count at +ψ, at −ψ)
    for (size_t i = 0; i < maps.psi.size(); ++i) {
      const double d = st.to_study_psi(maps.psi[i]) * kDeg;
      const long key = std::lround(std::abs(d) * 1000);
      if (key == 0 || key == 180000) continue;
      auto& pr = pairs.emplace(key, std::make_pair(-1, -1)).first->second;
      (d > 0 ? pr.first : pr.second) = count(maps.at_psi[i], Cell::Feasible);
    }
    std::string txt;
    int equal = 0, total = 0;
    for (auto it = pairs.rbegin(); it != pairs.rend(); ++it) {
      if (it->second.first < 0 || it->second.second < 0) continue;
      ++total;
      equal += it->second.first == it->second.second;
      txt += (txt.empty() ? "" : ", ") + std::string("±") + fixed(it->first / 1000.0, 0) + "°: " +
             std::to_string(it->second.first) + " / " + std::to_string(it->second.second);
    }
    if (total)
      out.push_back({"Seed 000 §5.2.3 (" + st.name + ")", "The maps are symmetric in ψ (the maps of +ψ and −ψ agree).",
                     equal == total ? Verdict::Holds : Verdict::DoesNotHold,
                     "Feasible cells at +ψ / −ψ: " + txt + "; " + std::to_string(equal) + " of " + std::to_string(total) +
                         " pairs have equal counts."});
  }
  // The optimal ψ near 180°.
  {
    const Range own = optimum_range_deg(st, profile);
    const Range at_best = best ? optimum_range_deg(st, *best) : Range{};
    const auto near = [](const Range& r) { return r.n > 0 && r.far_from_180 <= 40; };
    const bool holds = near(own) && (!best || near(at_best));
    std::string txt = "Range of the pointwise optimum ψ along the path (study ψ): at the seed's x = " +
                      fixed(profile.x_m, 3) + " m, z = " + fixed(profile.z_m, 3) + " m " +
                      range_text(own) + " (" + std::to_string(own.n) + " of " +
                      std::to_string(profile.path.poses.size()) + " points feasible)";
    if (best)
      txt += "; at the best placement x = " + fixed(best->x_m, 3) + " m, z = " + fixed(best->z_m, 3) + " m " +
             range_text(at_best) + " (" + std::to_string(at_best.n) + " of " + std::to_string(best->path.poses.size()) +
             " points).";
    out.push_back({"Seed 000 §5.3, fig. 30 (" + st.name + ")", "The optimal ψ stays near 180° (within ±40°).",
                   holds ? Verdict::Holds : Verdict::DoesNotHold, txt});
    if (best && st.psi_shift_rad != 0) {
      const Range other = optimum_range_deg(st, *best, 180);
      out.push_back({"Seed 000 eq. (68) (" + st.name + ")",
                     "swivel maps the seed's flags by its printed eq. (68) (docs/kinematics.md, \"Seed 000's 16 flags\"); "
                     "with the other root of (68) the seed's ψ would be shifted by 180°.",
                     Verdict::Observation,
                     "With the other root, the optimum ψ at the best placement would span " + range_text(other) +
                         ", i.e. near 180°: the seed's claim may rest on that root. Not a verdict."});
    }
  }
  // x = 0.5, z = 0.3 feasible for every ψ.
  {
    const ProfileResults& pr = profile;
    const Robot& robot = st.robot;
    int feasible = 0, full = 0;
    for (size_t k = 0; k < pr.optimum.size(); ++k) feasible += pr.optimum[k].feasible;
    double worst = -1, L = 0;
    int wk = -1;
    for (size_t k = 0; k < pr.analysis.forms.size(); ++k) {
      if (pr.analysis.forms[k].reach != Reach::Ok) continue;
      bool all = false;
      for (int g : st.configurations)
        all = all || measure(pr.analysis.arcs[k][size_t(g)].all) >= 2 * kPi - 1e-9;
      full += all;
      const double q4 = std::abs(pr.analysis.forms[k].elbow[0].q4);
      if (q4 > worst) worst = q4, L = pr.analysis.forms[k].shoulder_wrist_m, wk = int(k);
    }
    const size_t n = pr.path.poses.size();
    std::string txt = std::to_string(full) + " of " + std::to_string(n) + " points are feasible for every ψ, " +
                      std::to_string(feasible) + " for some ψ.";
    if (wk >= 0)
      txt += " Worst point " + std::to_string(wk) + " (s = " + fixed(pr.path.s_m[size_t(wk)], 3) + " m): |q4| = " +
             fixed(worst * kDeg, 1) + "° against the limit " + fixed(robot.upper_rad[3] * kDeg, 1) +
             "°, shoulder–wrist distance " + fixed(L, 4) + " m (reach " + fixed(min_reach_m(robot), 3) + "…" +
             fixed(max_reach_m(robot), 3) + " m): the wrist comes too close to the shoulder for the elbow to stay "
             "within its limit.";
    out.push_back({"Seed 000 §5.3 (" + st.name + ")",
                   "The path at x = " + fixed(pr.x_m, 2) + " m, z = " + fixed(pr.z_m, 2) + " m is feasible for every ψ.",
                   full == int(n) ? Verdict::Holds : Verdict::DoesNotHold, txt});
  }
  // The sphere shell.
  out.push_back({"Seed 000 eq. (94) (" + st.name + ")",
                 "The sphere shell d_se² < ‖p − S‖² ≤ (d_se + d_ew)² on the flange position is the workspace.",
                 maps.shell_reach_disagreements == 0 ? Verdict::Holds : Verdict::DoesNotHold,
                 "It disagrees with the exact wrist-reach test on " + std::to_string(maps.shell_reach_disagreements) +
                     " of " + std::to_string(maps.grid.cells()) + " map cells."});
}

void plan_finding(const StudyRun& run, std::vector<Finding>& out) {
  const Study& st = run.study;
  const ProfileResults& pr = run.shown_as_posed();
  const Metric& m = st.metric;
  if (!pr.plan.found) {
    out.push_back({"Seed 001 §4.5 (" + st.name + ")", "A sequence within the joint and joint-speed limits exists.",
                   Verdict::DoesNotHold, "No plan at x = " + fixed(pr.x_m, 3) + " m, z = " + fixed(pr.z_m, 3) + " m: " + pr.plan.why + "."});
    return;
  }
  double opt = st.planner.objective == PlanObjective::Sum ? 0 : 1e300;
  int feasible = 0;
  for (const auto& o : pr.optimum)
    if (o.feasible) {
      ++feasible;
      opt = st.planner.objective == PlanObjective::Sum ? opt + o.metric : std::min(opt, o.metric);
    }
  double plan_ratio = 0, bc_ratio = 0;
  for (const auto& s : pr.plan.steps) plan_ratio = std::max(plan_ratio, s.speed_ratio);
  for (const auto& s : pr.best_constant.steps) bc_ratio = std::max(bc_ratio, s.speed_ratio);
  const bool holds = plan_ratio <= 1 + 1e-12 && (!pr.best_constant.found || pr.plan.objective >= pr.best_constant.objective) &&
                     pr.optimum_speed_ratio > 1;
  const std::string what = st.planner.objective == PlanObjective::Sum ? "Σ " + metric_name(m) : "worst " + metric_name(m);
  std::string txt = "At x = " + fixed(pr.x_m, 3) + " m, z = " + fixed(pr.z_m, 3) + " m, objective " + what +
                    ": pointwise optimum " + metric_text(m, opt) + " (max speed ratio " + fixed(pr.optimum_speed_ratio, 2) +
                    "), plan " + metric_text(m, pr.plan.objective) + " (max speed ratio " + fixed(plan_ratio, 3) + ")";
  txt += pr.best_constant.found ? ", best constant ψ " + metric_text(m, pr.best_constant.objective) + " (ψ = " +
                                      deg(st.to_study_psi(pr.best_constant.steps.front().psi)) + ", max speed ratio " +
                                      fixed(bc_ratio, 3) + ")."
                                : ", no constant ψ is feasible along the whole path.";
  out.push_back({"Seed 001 §4.5 (" + st.name + ")",
                 "The planner's sequence keeps every joint within its speed limit and scores at least the best constant "
                 "ψ, while the pointwise optimum breaks the speed limits.",
                 holds ? Verdict::Holds : Verdict::DoesNotHold, txt});
}


// Where a study adds a cell or constraints, the numbers the seeds' claims
// rest on, both ways: the findings above are computed as the seeds posed
// them (joint limits only).
void cell_findings(const StudyRun& run, std::vector<Finding>& out) {
  const StudyResults& r = run.results;
  if (!r.maps_as_posed) return;
  const Study& st = run.study;
  std::string txt = "Paths placed with some ψ per point: " + std::to_string(count(r.maps_as_posed->some_psi, Cell::Feasible)) +
                    " cells within the joint limits, " + std::to_string(count(r.maps.some_psi, Cell::Feasible)) +
                    " with the cell (" + std::to_string(count(r.maps.some_psi, Cell::Collision)) + " collide, " +
                    std::to_string(count(r.maps.some_psi, Cell::Constraint)) + " fail the constraints); one constant ψ: " +
                    std::to_string(count(r.maps_as_posed->constant_psi, Cell::Feasible)) + " and " +
                    std::to_string(count(r.maps.constant_psi, Cell::Feasible)) + ".";
  auto where = [&](const std::optional<Placement>& p) {
    if (!p || p->best < 0) return std::string("none");
    return "x = " + fixed(p->grid.x(p->best % p->grid.nx), 3) + " m, z = " + fixed(p->grid.z(p->best / p->grid.nx), 3) +
           " m (score " + metric_text(st.metric, p->cells[size_t(p->best)].score) + ")";
  };
  if (r.placement)
    txt += " Best placement within the joint limits: " + where(r.placement_as_posed) + "; with the cell: " + where(r.placement) + ".";
  out.push_back({"Cell of " + st.name, "The study's environment and constraints change the seeds' numbers as shown.",
                 Verdict::Observation, txt});
}

}  // namespace

std::vector<Finding> compute_findings(const std::vector<StudyRun>& runs, const PoseView& pose) {
  std::vector<Finding> out;
  for (const StudyRun& r : runs)
    if (r.study.name.rfind("seed000", 0) == 0) seed000_findings(r, out);
  for (const StudyRun& r : runs) cell_findings(r, out);
  // Seed 001: q4 and the eight solutions, at the analysed pose.
  {
    double dev = 0;
    int which = 0;
    for (int g = 0; g < 8; ++g)
      if (pose.q4_deviation_rad[size_t(g)] >= dev) dev = pose.q4_deviation_rad[size_t(g)], which = g;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1e", dev * kDeg);
    out.push_back({"Seed 001 §2.4 (" + pose.study->name + ")", "q4 does not depend on ψ.",
                   dev < 1e-9 ? Verdict::Holds : Verdict::DoesNotHold,
                   "Over " + std::to_string(pose.sweep.psi.size()) + " ψ samples of each configuration, max |q4(ψ) − q4(ψ₀)| = " +
                       std::string(buf) + "° (gc " + std::to_string(which) + "); |q4| = " +
                       fixed(std::abs(pose.forms.elbow[0].q4) * kDeg, 4) + "° in every configuration."});
    int distinct = 0, within = 0, with_arcs = 0;
    for (int a = 0; a < 8; ++a) {
      bool unique = true;
      for (int b = 0; b < a; ++b)
        unique = unique && (pose.at_zero[size_t(a)].q - pose.at_zero[size_t(b)].q).cwiseAbs().maxCoeff() > 1e-6;
      distinct += unique;
      within += pose.at_zero[size_t(a)].within_limits;
      with_arcs += !pose.arcs.gc[size_t(a)].all.empty();
    }
    const Vec3 p = pose.pose.p;
    out.push_back({"Seed 001 §2.4, fig. 2.18 (" + pose.study->name + ")",
                   "The pose [" + fixed(p.x(), 2) + ", " + fixed(p.y(), 2) + ", " + fixed(p.z(), 2) + "] m has 8 IK solutions.",
                   distinct == 8 ? Verdict::Holds : Verdict::DoesNotHold,
                   std::to_string(distinct) + " distinct solutions at ψ = 0 (" + std::to_string(within) +
                       " of them within the joint limits); " + std::to_string(with_arcs) +
                       " of 8 configurations are within the limits for some ψ."});
  }
  for (const StudyRun& r : runs) plan_finding(r, out);
  return out;
}

void add_findings_section(Document& doc, const std::vector<Finding>& findings) {
  doc.section("Findings");
  int holds = 0, not_holds = 0;
  for (const auto& f : findings) holds += f.verdict == Verdict::Holds, not_holds += f.verdict == Verdict::DoesNotHold;
  doc.paragraph("Each claim of the seeds that these studies can test, with the numbers computed in this run: " +
                std::to_string(holds) + " hold, " + std::to_string(not_holds) + " do not hold, " +
                std::to_string(int(findings.size()) - holds - not_holds) + " observation(s).");
  for (const Finding& f : findings) {
    Block b;
    const double label_w = 84;
    b.height = [f, label_w](cairo_t* cr, double w) {
      return std::max(18.0, font::body_bold.size_pt * 1.5 + wrapped_height(cr, f.claim, font::body_bold, w - label_w - 8) +
                                wrapped_height(cr, f.numbers, font::body, w - label_w - 8) + 4);
    };
    b.draw = [f, label_w](cairo_t* cr, const Rect& a) {
      const char* label = f.verdict == Verdict::Holds ? "HOLDS" : f.verdict == Verdict::DoesNotHold ? "DOES NOT HOLD" : "OBSERVATION";
      const charts::Rgb col = f.verdict == Verdict::Holds ? charts::hex(0x1a7837)
                              : f.verdict == Verdict::DoesNotHold ? charts::hex(0xb2182b)
                                                                  : charts::hex(0x555555);
      charts::set_source(cr, col);
      cairo_rectangle(cr, a.x, a.y + 1, label_w - 6, 15);
      if (f.verdict == Verdict::Observation) {
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
      } else {
        cairo_fill(cr);
      }
      charts::set_source(cr, f.verdict == Verdict::Observation ? col : charts::Rgb{1, 1, 1});
      charts::draw_text(cr, label, a.x + (label_w - 6) / 2, a.y + 8.5, font::table_bold, charts::HAlign::Center,
                        charts::VAlign::Middle);
      const double x = a.x + label_w + 2, w = a.w - label_w - 8;
      charts::set_source(cr, {0.35, 0.35, 0.35});
      charts::draw_text(cr, f.source, x, a.y + font::table.size_pt, font::table, charts::HAlign::Left, charts::VAlign::Baseline);
      double y = a.y + font::body_bold.size_pt * 1.5;
      y += draw_wrapped(cr, f.claim, font::body_bold, x, y, w);
      draw_wrapped(cr, f.numbers, font::body, x, y, w);
    };
    doc.block(std::move(b));
  }
}

}  // namespace swivel::report
