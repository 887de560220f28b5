#include "analysis/arcs.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/input_error.hpp"

namespace swivel {
namespace {

// A sinusoid a·sinψ + b·cosψ + c.
struct Sinusoid {
  double a = 0, b = 0, c = 0;
  double at(double s, double co) const { return a * s + b * co + c; }
  Sinusoid operator*(double k) const { return {a * k, b * k, c * k}; }
  Sinusoid operator+(const Sinusoid& o) const { return {a + o.a, b + o.b, c + o.c}; }
  Sinusoid operator-(const Sinusoid& o) const { return {a - o.a, b - o.b, c - o.c}; }
};

Sinusoid entry(const Mat3& A, const Mat3& B, const Mat3& C, int r, int col) { return {A(r, col), B(r, col), C(r, col)}; }

// The forms of one joint of one elbow sign, for σ = +1; ψ is Shimizu's.
struct JointForm {
  bool cosine = false;  // q = σ acos(w) (w in `u`), else q = atan2(σu, σv)
  bool constant = false;
  Sinusoid u, v;
  double q4 = 0;
};

// Joint forms in the notation of ik.cpp: ⁰R₃ columns give the shoulder
// (M = ⁰R₃·Rx(−90°): m02 = R03(0,1), m12 = R03(1,1), m22 = R03(2,1),
// m21 = −R03(2,2), m20 = R03(2,0)) and ⁴R₇ the wrist.
JointForm joint_form(const SwivelForms::Elbow& el, int joint) {
  JointForm f;
  switch (joint) {
    case 0: f.u = entry(el.As, el.Bs, el.Cs, 1, 1); f.v = entry(el.As, el.Bs, el.Cs, 0, 1); break;
    case 1: f.cosine = true; f.u = entry(el.As, el.Bs, el.Cs, 2, 1); break;
    case 2: f.u = entry(el.As, el.Bs, el.Cs, 2, 2) * -1.0; f.v = entry(el.As, el.Bs, el.Cs, 2, 0) * -1.0; break;
    case 3: f.constant = true; f.q4 = el.q4; break;
    case 4: f.u = entry(el.Aw, el.Bw, el.Cw, 1, 2); f.v = entry(el.Aw, el.Bw, el.Cw, 0, 2); break;
    case 5: f.cosine = true; f.u = entry(el.Aw, el.Bw, el.Cw, 2, 2); break;
    case 6: f.u = entry(el.Aw, el.Bw, el.Cw, 2, 1); f.v = entry(el.Aw, el.Bw, el.Cw, 2, 0) * -1.0; break;
  }
  return f;
}

int sign_for(int gc, int joint) {
  if (joint < 3) return arm_sign(gc);
  if (joint > 3) return wrist_sign(gc);
  return 1;
}

// The joint's value at Shimizu ψ (the same closed form the IK evaluates).
double joint_value(const JointForm& f, int sigma, double psi) {
  if (f.constant) return f.q4;
  const double s = std::sin(psi), c = std::cos(psi);
  if (f.cosine) return sigma * std::acos(std::clamp(f.u.at(s, c), -1.0, 1.0));
  return std::atan2(sigma * f.u.at(s, c), sigma * f.v.at(s, c));
}

// Roots of g(ψ) = A sinψ + B cosψ + C with the sign of g' there:
// A sinψ + B cosψ = R sin(ψ + φ), φ = atan2(B, A), so ψ = asin(−C/R) − φ
// (g' = +R√(1−k²)) and ψ = π − asin(−C/R) − φ (g' = −R√(1−k²)). A double root
// (|C| = R, the curve touches the level) changes nothing and is dropped;
// A = B = 0 has no isolated roots.
struct Root {
  double psi;
  int slope;  // sign of g'(ψ)
};

void sinusoid_roots(const Sinusoid& g, std::vector<Root>& out) {
  const double R = std::hypot(g.a, g.b);
  if (!(R > 1e-15)) return;
  const double k = -g.c / R;
  if (!(std::abs(k) < 1.0)) return;
  const double phi = std::atan2(g.b, g.a), as = std::asin(k);
  out.push_back({wrap_angle(as - phi), +1});
  out.push_back({wrap_angle(kPi - as - phi), -1});
}

// Where the joint (sign σ) passes through the angle θ, with the sign of
// dq/dψ there (Shimizu ψ).
//  - Tangent type: q − θ ≈ g/h near a crossing, g = u cosθ − v sinθ and
//    h = u sinθ + v cosθ; the branch (σu, σv) passes θ where g = 0 and
//    σh > 0 (σh < 0 is θ + π), and q rises with σ·g'.
//  - Cosine type: q = σ acos(w) passes θ where w = cos θ, if σθ ∈ [0, π];
//    dq/dψ = −σ w'/√(1 − w²).
void crossings(const JointForm& f, int sigma, double th, std::vector<Root>& out) {
  std::vector<Root> roots;
  if (f.cosine) {
    if (sigma * th < 0 || sigma * th > kPi) return;
    sinusoid_roots(f.u - Sinusoid{0, 0, std::cos(th)}, roots);
    for (const Root& r : roots) out.push_back({r.psi, -sigma * r.slope});
    return;
  }
  const double ct = std::cos(th), st = std::sin(th);
  sinusoid_roots(f.u * ct - f.v * st, roots);
  for (const Root& r : roots) {
    const double s = std::sin(r.psi), c = std::cos(r.psi);
    if (sigma * (f.u.at(s, c) * st + f.v.at(s, c) * ct) > 0) out.push_back({r.psi, sigma * r.slope});
  }
}

// An event on the circle: at ψ the set is entered (+1) or left (−1).
struct Event {
  double psi;
  int enter;
};

// Rising through the upper limit leaves the set, rising through the lower
// one enters it.
void limit_events(const JointForm& f, int sigma, double lo, double hi, std::vector<Event>& ev) {
  std::vector<Root> r;
  crossings(f, sigma, lo, r);
  for (const Root& x : r) ev.push_back({x.psi, x.slope});
  r.clear();
  crossings(f, sigma, hi, r);
  for (const Root& x : r) ev.push_back({x.psi, -x.slope});
}

// ψ where u = v = 0: the tangent-type joint is undefined and jumps.
void jump_points(const JointForm& f, std::vector<double>& out) {
  if (f.cosine || f.constant) return;
  std::vector<Root> roots;
  sinusoid_roots(f.u, roots);
  for (const Root& r : roots) {
    const double v = f.v.at(std::sin(r.psi), std::cos(r.psi));
    if (std::abs(v) < 1e-12) out.push_back(r.psi);
  }
}

IntervalSet joint_set(const JointForm& f, int sigma, double lo, double hi, double offset) {
  if (f.constant) return (f.q4 >= lo && f.q4 <= hi) ? full_circle() : IntervalSet{};
  std::vector<Event> ev;
  limit_events(f, sigma, lo, hi, ev);
  std::vector<double> jumps;
  jump_points(f, jumps);
  auto feasible_at = [&](double psi_sh) {
    const double q = joint_value(f, sigma, psi_sh);
    return q >= lo && q <= hi;
  };
  if (ev.empty() && jumps.empty()) return feasible_at(0.0) ? full_circle() : IntervalSet{};
  if (!jumps.empty()) {
    // Rare (a pose exactly singular at some ψ): classify each piece between
    // consecutive events and jumps by the joint's value at its middle.
    std::vector<double> cuts;
    for (const Event& e : ev) cuts.push_back(e.psi);
    cuts.insert(cuts.end(), jumps.begin(), jumps.end());
    std::sort(cuts.begin(), cuts.end());
    IntervalSet out;
    for (size_t i = 0; i < cuts.size(); ++i) {
      const double a = cuts[i], len = (i + 1 < cuts.size() ? cuts[i + 1] : cuts[0] + 2 * kPi) - a;
      if (len > 0 && feasible_at(a + len / 2)) {
        const IntervalSet piece = arc(a + offset, len);
        out.insert(out.end(), piece.begin(), piece.end());
      }
    }
    return normalized(out);
  }
  std::sort(ev.begin(), ev.end(), [](const Event& x, const Event& y) { return x.psi < y.psi; });
  // Each stretch between consecutive events has the state the first one
  // set; the events alternate for consistent data.
  IntervalSet out;
  for (size_t i = 0; i < ev.size(); ++i) {
    if (ev[i].enter <= 0) continue;
    const size_t j = (i + 1) % ev.size();
    double len = ev[j].psi - ev[i].psi;
    if (j <= i) len += 2 * kPi;
    const IntervalSet piece = arc(ev[i].psi + offset, len);
    out.insert(out.end(), piece.begin(), piece.end());
  }
  return normalized(out);
}

}  // namespace

ConfigurationArcs configuration_arcs(const Robot& robot, const SwivelForms& forms, int gc) {
  ConfigurationArcs out;
  const auto& el = forms.for_gc(gc);
  for (int j = 0; j < 7; ++j)
    out.joint[j] = joint_set(joint_form(el, j), sign_for(gc, j), robot.lower_rad[j], robot.upper_rad[j], el.psi_offset);
  out.arm = intersect(intersect(out.joint[0], out.joint[1]), intersect(out.joint[2], out.joint[3]));
  out.wrist = intersect(intersect(out.joint[4], out.joint[5]), out.joint[6]);
  out.all = intersect(out.arm, out.wrist);
  return out;
}

FeasibleArcs feasible_arcs(const Robot& robot, const SwivelForms& forms) {
  FeasibleArcs out;
  out.reach = forms.reach;
  if (forms.reach != Reach::Ok) return out;
  for (int gc = 0; gc < 8; ++gc) {
    out.gc[gc] = configuration_arcs(robot, forms, gc);
    out.union_all = unite(out.union_all, out.gc[gc].all);
  }
  return out;
}

FeasibleArcs feasible_arcs(const Robot& robot, const Pose& flange, PsiReference ref) {
  return feasible_arcs(robot, swivel_forms(robot, flange, ref));
}

std::vector<double> joint_crossings(const SwivelForms& forms, int gc, int joint, double level) {
  const auto& el = forms.for_gc(gc);
  const JointForm f = joint_form(el, joint);
  std::vector<double> out;
  if (f.constant) return out;
  std::vector<Root> r;
  crossings(f, sign_for(gc, joint), level, r);
  for (const Root& x : r) out.push_back(wrap_angle(x.psi + el.psi_offset));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<double> branch_points(const SwivelForms& forms, int gc) {
  std::vector<double> out;
  const auto& el = forms.for_gc(gc);
  for (int j : {0, 2, 4, 6}) {
    const auto w = joint_crossings(forms, gc, j, kPi);
    out.insert(out.end(), w.begin(), w.end());
    std::vector<double> jumps;
    jump_points(joint_form(el, j), jumps);
    for (double p : jumps) out.push_back(wrap_angle(p + el.psi_offset));
  }
  std::sort(out.begin(), out.end());
  return out;
}

const IntervalSet& select(const ConfigurationArcs& arcs, const std::string& joints) {
  if (joints == "all") return arcs.all;
  if (joints == "arm") return arcs.arm;
  if (joints == "wrist") return arcs.wrist;
  if (joints.size() == 1 && joints[0] >= '1' && joints[0] <= '7') return arcs.joint[joints[0] - '1'];
  throw InputError("--joints: '" + joints + "' is not a joint group (allowed: all, arm, wrist, 1..7)");
}

}  // namespace swivel
