// The certified march (docs/collision.md, "Algorithm"). Within each
// joint-limit interval [lo, hi] of a configuration, from lo upwards:
//  - at ψ₀, every checked pair whose certificate does not cover ψ₀ is
//    queried: its sphere covers give node pairs (i, j) with lower bounds
//    D_ij and local lever arms (docs/collision.md, "Local levers and cheap
//    lower bounds"); the certificate |ψ − ψ₀| ≤ r needs r·V_ij(r) ≤ D_ij −
//    padding − ε for every node pair (motion_bound.hpp). The covers alone
//    are taken when their window is at least cheap_ratio of the best any
//    exact distance could give; else FCL's collision test (where the covers
//    may touch) and distance d raise every D_ij to at least d. Mesh pairs
//    are certified by a branch and bound over their triangles instead
//    (triangles()). ψ₀ is free when every pair is certified there; the march
//    moves to the nearest certificate end.
//  - a pair's query may be centred ahead of ψ₀ (certify()); links 3 and 4
//    against what does not move with ψ are certified on [ψ₀, ψ₀ + r]; and a
//    window certified in a configuration that moves the pair alike
//    (PoseShare, shared_mask()) is taken as it is.
//  - when the steps shrink below tolerance/4 (a contact ahead), it probes
//    tolerance/2 ahead: a collision there starts a blocked arc, found to end
//    by steps of blocked_step_rad and bisection to tolerance/4.
// Only certified windows are reported free; whatever is not covered is
// blocked. Pairs between parts that do not move with ψ (base, flange, tool,
// obstacles; link 1 against the floor) get one query per pose.
#include "meshes/collision/free_arcs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meshes/collision/motion_bound.hpp"
#include "meshes/collision/triangle_distance.hpp"
#include "meshes/collision/turning.hpp"

namespace swivel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kWholeCircle = 2 * kPi;

struct Marcher {
  const CollisionScene& scene;
  const SwivelForms& forms;
  int gc;
  const FreeArcOptions& opt;
  const MotionBound& mb;
  size_t queries = 0;

  struct Cert {
    double lo = 1, hi = 0;  // certified free on [lo, hi]; empty when lo > hi
    bool static_pair = false;
  };
  // What the configurations of the pose share (pose_share.hpp): the answers
  // of the pairs whose distance changes with neither ψ nor the configuration
  // (parts fixed with the base or the flange, link 1 against the floor), the
  // speed bounds, the certified windows.
  PoseShare& share;
  std::vector<int> share_key;  // per pair: gc & shared_mask(), the index into share.windows
  std::vector<bool> shares;    // per pair: some other configuration moves it alike (shared_mask() != 7)
  std::vector<Cert> cert;
  std::vector<double> slack;  // per pair
  std::vector<bool> exact;    // per pair: pair_distance is exact whatever rel_err (distance_is_exact)
  std::vector<int> moving_body;  // per part: its body index when it moves with ψ, -1 otherwise

  struct Event {
    double psi;
    int pair;
    bool grazing;
  };
  std::vector<Event> events;
  int hint = -1;  // the pair that collided last: tried first

  Marcher(const CollisionScene& s, const SwivelForms& f, int g, const FreeArcOptions& o, PoseShare& sh)
      : scene(s), forms(f), gc(g), opt(o), mb(motion_of(sh, s, f, g)), share(sh) {
    share.statics.resize(s.pairs.size(), -1);
    share.windows.resize(s.pairs.size());
    share.blocked.resize(s.pairs.size());
    for (const CheckedPair& p : s.pairs) {
      const int mask = shared_mask(s.parts[p.a].body, s.parts[p.b].body);
      share_key.push_back(g & mask);
      shares.push_back(mask != 7);
    }
    moving_body.assign(s.parts.size(), -1);
    for (size_t i = 0; i < s.parts.size(); ++i) {
      const int b = s.parts[i].body;
      if (b >= 1 && b <= 6) moving_body[i] = b;
    }
    cert.resize(s.pairs.size());
    // The slack subtracted from a pair's distances: the GJK tolerance of
    // FCL's distances and of its collision test, the reference "in
    // collision" (both 1e-9 m, clearance.cpp), and rounding. Only a mesh
    // against a sphere is in closed form on both sides (FCL's
    // sphere–triangle test is exact): rounding alone.
    for (const CheckedPair& p : s.pairs) {
      exact.push_back(distance_is_exact(s, p));
      const bool closed_both = exact.back() && s.parts[p.b].shapes[0].kind == CollisionShape::Kind::Sphere;
      slack.push_back(closed_both ? o.exact_slack_m : o.distance_slack_m);
    }
    world_centres.resize(s.parts.size());
    for (size_t i = 0; i < s.pairs.size(); ++i) mesh_pair.push_back(eligible(static_cast<int>(i)) ? 1 : 0);
    last_radius.assign(s.pairs.size(), 0.0);
    ahead_radius.assign(s.pairs.size(), 0.0);
    for (size_t i = 0; i < s.pairs.size(); ++i)
      cert[i].static_pair = (moving_body[s.pairs[i].a] < 0 && moving_body[s.pairs[i].b] < 0) ||
                            (s.parts[s.pairs[i].a].body == 1 && s.parts[s.pairs[i].b].floor);  // body 1 turns about the vertical J1 axis
  }

  double pair_speed(int i, double psi, double h) const {
    const ScenePart &pa = scene.parts[scene.pairs[i].a], &pb = scene.parts[scene.pairs[i].b];
    if (pa.body >= 0 && pb.body >= 0) return mb.relative_speed(pa.body, pb.body, psi, h);  // a link pair
    const std::array<double, 9> v = mb.speeds(psi, h);
    double s = 0;
    for (int part : {scene.pairs[i].a, scene.pairs[i].b})
      if (moving_body[part] >= 0) s += v[moving_body[part]];
    return s;
  }

  // ---- The certificate of one pair at ψ (docs/collision.md, "Local levers") --
  // Per pair of cover spheres (i of a, j of b): D_ij, a lower bound of the
  // distance between the geometry inside them less padding and slack, and
  // the lever arms their points have; the pair is certified on |ψ − ψ₀| ≤ r
  // when r·V_ij(r) ≤ D_ij for every (i, j).
  struct Entry {
    double D;     // lower bound less padding and slack
    double span;  // 2ρ_i + 2ρ_j: the distance of the two groups is ≤ lower bound + span
    double wa, wb;      // world levers (factors())
    double ax, s, w;    // chain levers of the later body's sphere (link pairs)
    double j3 = 0;      // and its lever about joint 3's axis when that body is 4
    int na = 0, nb = -1;  // the cover nodes
  };
  struct Fac {
    double Fa = 0, Fb = 0, Qc = 0, QS = 0, QW = 0, Q3 = 0, cap = kInf;  // Q3: joint 3's rate, apart from QS, when the later body is 4
    bool chain = false;
  };
  std::vector<Entry> entries, best;
  std::vector<std::pair<double, Entry>> heap;
  std::vector<std::vector<Vec3>> world_centres;  // per robot part, at `centres_psi`
  double centres_psi = std::nan("");
  size_t bound_queries = 0;

  static double times(double f, double lever) { return lever == 0 ? 0.0 : f * lever; }  // a point on the axis does not move

  Fac factors(int i, double psi, double h) const {
    const CheckedPair& p = scene.pairs[i];
    const ScenePart &pa = scene.parts[p.a], &pb = scene.parts[p.b];
    const std::array<double, 8> Q = mb.joint_rates(psi, h);
    Fac f;
    f.cap = pair_speed(i, psi, h);  // the whole-body bound, also valid
    const std::array<double, 9> F = pb.floor ? mb.floor_factors(Q) : mb.factors(Q);
    f.Fa = F[pa.body];
    if (pb.body < 0) return f;
    f.Fb = F[pb.body];
    int ca = pa.body == kToolBody ? 7 : pa.body, cb = pb.body == kToolBody ? 7 : pb.body;
    if (ca > cb) std::swap(ca, cb);
    f.chain = true;
    f.Qc = cb == 4 ? 0.0 : Q[cb];
    for (int m = ca + 1; m < cb; ++m) (m == 3 && cb == 4 ? f.Q3 : m <= 3 ? f.QS : f.QW) += Q[m];  // Q[4] = 0
    return f;
  }

  // The chain levers of node i of `body`, the later of a link pair's two.
  void later_levers(Entry& e, int body, int i) const {
    e.ax = mb.axis(body, i), e.s = mb.s(body, i), e.w = mb.w(body, i), e.j3 = mb.j3(body, i);
  }

  static double speed(const Entry& e, const Fac& f) {
    double v = std::min(f.cap, times(f.Fa, e.wa) + times(f.Fb, e.wb));
    if (f.chain) v = std::min(v, times(f.Qc, e.ax) + times(f.QS, e.s) + times(f.QW, e.w) + times(f.Q3, e.j3));
    return v;
  }

  static double smallest_ratio(const std::vector<Entry>& E, const Fac& f) {
    double m = kInf;
    for (const Entry& e : E) m = std::min(m, e.D / speed(e, f));
    return m;
  }

  // The largest radius r found with r·V_ij(r) ≤ D_ij for all entries (V
  // non-decreasing in r): from r ≤ min D/V(0), then bisection.
  double radius(int i, double psi, const std::vector<Entry>& E) const {
    if (E.empty()) return kWholeCircle;
    double hi = std::min(kWholeCircle, smallest_ratio(E, factors(i, psi, 0)));
    if (!(hi > 0)) return 0;
    const Fac fh = factors(i, psi, hi);
    std::vector<Entry> binding;  // entries that could stop a radius ≤ hi
    for (const Entry& e : E)
      if (!(hi * speed(e, fh) <= e.D)) binding.push_back(e);
    if (binding.empty()) return hi;
    double lo = std::min(hi, std::max(0.0, smallest_ratio(binding, fh)));  // V(lo) ≤ V(hi): lo·V(lo) ≤ D
    auto holds = [&](double h) {
      const Fac f = factors(i, psi, h);
      for (const Entry& e : binding)
        if (!(h * speed(e, f) <= e.D)) return false;
      return true;
    };
    // Halving first (the bound may be +inf on wide windows), then bisection.
    for (double h = 0.5 * hi; h > lo; h *= 0.5) {
      if (holds(h)) {
        lo = h;
        break;
      }
      hi = h;
    }
    for (int it = 0; it < 6; ++it) {
      const double mid = 0.5 * (lo + hi);
      (holds(mid) ? lo : hi) = mid;
    }
    return lo;
  }

  const std::vector<Vec3>& centres(int part, const PartPoses& poses, double psi) {
    if (!(centres_psi == psi)) {
      for (auto& v : world_centres) v.clear();
      centres_psi = psi;
    }
    std::vector<Vec3>& v = world_centres[part];
    if (v.empty()) {
      const ScenePart& sp = scene.parts[part];
      const Pose T = sp.body >= 0 ? poses.body[sp.body] : Pose{};
      for (const CoverNode& c : sp.cover) v.push_back(T.R * c.sphere.centre + T.p);
    }
    return v;
  }

  // The entry of nodes na of a and nb of b (nb = −1: b's primitives or the
  // floor), its lower bound raised to `floor_d` (a lower bound of the whole
  // pair's distance, less margin).
  Entry entry(int i, int na, int nb, const PartPoses& poses, double psi, double floor_d) {
    const CheckedPair& p = scene.pairs[i];
    const ScenePart &pa = scene.parts[p.a], &pb = scene.parts[p.b];
    const Vec3& ca = centres(p.a, poses, psi)[na];
    const double ra = pa.cover[na].sphere.radius;
    const double margin = scene.env.padding_m + slack[i];
    Entry e{0, 0, mb.world(pa.body, na), 0, 0, 0, 0};
    e.na = na, e.nb = nb;
    if (nb < 0) {
      double lb = kInf;
      if (pb.floor) lb = ca.z() - ra - *scene.env.floor_z_m;
      else
        for (const CollisionShape& sh : pb.shapes) lb = std::min(lb, ball_primitive_distance(ca, ra, sh, sh.offset));
      e.D = std::max(lb - margin, floor_d);
      e.span = 2 * ra;
      return e;
    }
    const Vec3& cb = centres(p.b, poses, psi)[nb];
    const double rb = pb.cover[nb].sphere.radius;
    e.D = std::max((ca - cb).norm() - ra - rb - margin, floor_d);
    e.span = 2 * (ra + rb);
    if (pb.body < 0) return e;  // a mesh obstacle
    e.wb = mb.world(pb.body, nb);
    const int cha = pa.body == kToolBody ? 7 : pa.body, chb = pb.body == kToolBody ? 7 : pb.body;
    later_levers(e, chb >= cha ? pb.body : pa.body, chb >= cha ? nb : na);
    return e;
  }

  // The entries of pair i at ψ: from the two roots, best first (smallest
  // D/V at the rates of ψ itself), the limiting node pair is split into
  // its children until the limiting one is a pair of leaves. Every list on
  // the way covers the whole geometry of both parts, so any is valid.
  void make_entries(int i, const PartPoses& poses, double psi, double floor_d) {
    entries.clear();
    const CheckedPair& p = scene.pairs[i];
    const ScenePart &pa = scene.parts[p.a], &pb = scene.parts[p.b];
    // b's own cover for robot parts and mesh obstacles; primitive obstacles and the floor by their exact solids.
    const bool b_tree = pb.body >= 0 ? !pb.cover.empty()
                                     : !pb.floor && std::any_of(pb.shapes.begin(), pb.shapes.end(), [](const CollisionShape& s) {
                                         return s.kind == CollisionShape::Kind::Mesh;
                                       });
    if (pa.cover.empty()) return;
    const Fac f0 = factors(i, psi, 0);
    auto key = [&](const Entry& e) {
      const double k = e.D / speed(e, f0);
      return std::isnan(k) ? -kInf : k;  // 0/0: touching and not moving, the most limiting
    };
    auto later = [&](const std::pair<double, Entry>& x, const std::pair<double, Entry>& y) { return x.first > y.first; };
    heap.clear();
    heap.push_back({0.0, entry(i, 0, b_tree ? 0 : -1, poses, psi, floor_d)});
    heap.back().first = key(heap.back().second);
    for (int pops = 0; pops < 4000 && !heap.empty(); ++pops) {
      const Entry top = heap.front().second;
      if (!(heap.front().first < kWholeCircle)) break;
      const int ka = pa.cover[top.na].children, kb = top.nb < 0 ? 0 : pb.cover[top.nb].children;
      if (ka == 0 && kb == 0) break;  // the limit is a pair of leaves
      std::pop_heap(heap.begin(), heap.end(), later);
      heap.pop_back();
      const bool split_a = kb == 0 || (ka > 0 && pa.cover[top.na].sphere.radius >= pb.cover[top.nb].sphere.radius);
      const CoverNode& n = split_a ? pa.cover[top.na] : pb.cover[top.nb];
      for (int c = n.first_child; c < n.first_child + n.children; ++c) {
        Entry e = split_a ? entry(i, c, top.nb, poses, psi, floor_d) : entry(i, top.na, c, poses, psi, floor_d);
        heap.push_back({key(e), e});
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
    for (const auto& h : heap) entries.push_back(h.second);
  }

  // ---- The certificate of a pair of triangle meshes (docs/collision.md,
  // "Branch and bound over the triangles") ---------------------------------
  // For a mesh part a against a mesh part b, the floor, or a box, cylinder
  // or sphere obstacle, on the window |ψ − ψ₀| ≤ H: a pair of triangles
  // (t, u) at distance d stays apart for |ψ − ψ₀| ≤ (d − margin)/V, V the
  // speed bound (speed(), at h = H) of the smallest pair of cover nodes
  // holding them — or of any pair above, whichever is smaller. A node pair
  // whose balls are D apart bounds every triangle pair below it by
  // (D − margin)/V. Link 3 or 4 against a part that does not move with ψ
  // also has the closed-form windows of turning.hpp (balls; triangles above
  // the plane of their nearest pair), ahead of ψ₀ only, and takes the wider:
  // its certificate is [ψ₀, ψ₀ + r]. The search over both trees skips a
  // node pair whose bound is at least best/(1 + kRelative) (best the
  // smallest window found so far) and answers the least of best and the
  // bounds skipped: a certified radius within a factor 1 + kRelative of the
  // largest these bounds give, never above H (4H for turning pairs, whose
  // windows hold at any width). Triangle distances are in closed form
  // (triangle_distance.hpp; GJK for cylinder caps). False when some
  // triangle pair is within margin.
  // kRelativeTurning: nearing a contact, each step goes at most a share
  // 1/(1 + kRelative) of the way there, so a turning pair (whose windows are
  // nearly the exact time to contact) closes in faster with a tighter search;
  // 0.5 against 1, 0.25, 0.1 on the benchmark (docs/performance.md).
  static constexpr double kRelative = 1.0, kRelativeTurning = 0.5;
  std::vector<int> mesh_pair;  // per pair: 1 when certified by triangles(), 0 otherwise

  bool eligible(int i) const {
    const ScenePart &pa = scene.parts[scene.pairs[i].a], &pb = scene.parts[scene.pairs[i].b];
    if (pa.body < 0 || !pa.meshes_only) return false;
    if (pb.floor) return true;
    if (pb.body >= 0) return pb.meshes_only;
    if (pb.shapes.size() != 1) return false;
    return pb.shapes[0].kind == CollisionShape::Kind::Mesh ? pb.meshes_only : true;
  }

  // Link 3 or 4 against a part that does not move with ψ (the turning
  // windows of turning.hpp), among the mesh pairs of triangles(). Their
  // certificates hold ahead of ψ₀ only.
  bool turning_pair(int i) const {
    if (!mesh_pair[i]) return false;
    const int a = scene.parts[scene.pairs[i].a].body, b = scene.parts[scene.pairs[i].b].body;
    auto still = [](int body) { return body < 0 || body == 0 || body == 7 || body == kToolBody; };
    return ((a == 3 || a == 4) && still(b)) || ((b == 3 || b == 4) && still(a));
  }

  struct Search {
    int na, nb;  // nb = −1: b's solid
    double v;    // the speed bound in force (the least of those above)
    double key;  // the bound of every triangle pair below
  };
  std::vector<Search> search_stack;
  std::vector<Triangle3> moved;       // b's triangles of a leaf pair, in a's frame
  std::vector<CoverSphere> moved_balls;  // and their balls

  bool triangles(int i, const PartPoses& poses, double psi, double H, double& r) {
    const CheckedPair& p = scene.pairs[i];
    const ScenePart &pa = scene.parts[p.a], &pb = scene.parts[p.b];
    const double margin = scene.env.padding_m + slack[i];
    const Fac f = factors(i, psi, H);
    const Pose Ta = poses.body[pa.body];
    const bool solid = pb.floor || pb.cover.empty() || (pb.body < 0 && pb.shapes[0].kind != CollisionShape::Kind::Mesh);
    // The floor: heights in the world, z = row 2 of Ta applied to a's points.
    const Eigen::RowVector3d up = Ta.R.row(2);
    const double above = Ta.p.z() - (pb.floor ? *scene.env.floor_z_m : 0.0);
    // Everything in a's frame: b's nodes by `rel`, the solid by `at`.
    const Pose rel = compose(inverse(Ta), pb.body >= 0 ? poses.body[pb.body] : Pose{});
    const Pose at = solid && !pb.floor ? compose(inverse(Ta), pb.shapes[0].offset) : Pose{};
    const int cha = pa.body == kToolBody ? 7 : pa.body, chb = pb.body == kToolBody ? 7 : pb.body;
    auto node_speed = [&](int na, int nb) {
      Entry e{0, 0, mb.world(pa.body, na), 0, 0, 0, 0};
      if (pb.body >= 0 && nb >= 0) {
        e.wb = mb.world(pb.body, nb);
        later_levers(e, chb >= cha ? pb.body : pa.body, chb >= cha ? nb : na);
      }
      return speed(e, f);
    };
    auto ratio = [](double d, double v) { return d > 0 ? (v > 0 ? d / v : kInf) : (d == 0 && v == 0 ? kInf : -kInf); };
    // Link 3 or 4 against a part that does not move with ψ: the closed-form
    // windows of Turning as well (world coordinates), the larger one taken.
    const bool turn_a = turning_pair(i) && (pa.body == 3 || pa.body == 4), turn_b = turning_pair(i) && !turn_a;
    const Turning turning{forms.shoulder, forms.u_sw, true};  // windows ahead only: the certificate is [ψ₀, ψ₀ + r]
    const Pose Tb = pb.body >= 0 ? poses.body[pb.body] : Pose{};
    auto world_a = [&](const Vec3& x) { return Vec3(Ta.R * x + Ta.p); };
    auto combine = [&](double by_speed, double by_turning) { return std::max(std::min(by_speed, H), by_turning); };
    // The window of a (turning) ball or triangle against the floor or solid.
    auto solid_window = [&](const Vec3& centre, const auto& points, double radius) {
      if (pb.floor) return turning.above(points, radius, Vec3::UnitZ(), *scene.env.floor_z_m, margin);
      const Pose& P = pb.shapes[0].offset;
      const Vec3 k = nearest_on_solid(pb.shapes[0], P, centre), d = centre - k;
      if (!(d.norm() > 0)) return 0.0;
      const Vec3 n = d.normalized();
      return turning.above(points, radius, n, solid_support(pb.shapes[0], P, n), margin);
    };
    // The speed windows hold up to H only; the turning ones hold at any width.
    const double krel = turn_a || turn_b ? kRelativeTurning : kRelative;
    double best = turn_a || turn_b ? std::min(kWholeCircle, 4 * H) : H, skipped = kInf;
    auto skip = [&](double k) {
      if (k >= best / (1 + krel)) {
        skipped = std::min(skipped, k);
        return true;
      }
      return false;
    };
    auto bound = [&](int na, int nb, double v) {
      const CoverSphere& sa = pa.cover[na].sphere;
      double D;
      if (nb < 0 && pb.floor) D = up.dot(sa.centre) + above - sa.radius;
      else if (nb < 0) D = ball_primitive_distance(sa.centre, sa.radius, pb.shapes[0], at);
      else D = (sa.centre - (rel.R * pb.cover[nb].sphere.centre + rel.p)).norm() - sa.radius - pb.cover[nb].sphere.radius;
      if (!turn_a && !turn_b) return ratio(D - margin, v);
      const double by_speed = std::min(ratio(D - margin, v), H);
      if (by_speed >= best / (1 + krel)) return by_speed;  // skipped without the turning window
      const Vec3 ca = world_a(sa.centre);
      double w;
      if (nb < 0) {
        w = solid_window(ca, std::array<Vec3, 1>{ca}, sa.radius);
      } else {
        const CoverSphere& sb = pb.cover[nb].sphere;
        const Vec3 cb = Tb.R * sb.centre + Tb.p;
        w = turn_a ? turning.balls(ca, sa.radius, cb, sb.radius, margin) : turning.balls(cb, sb.radius, ca, sa.radius, margin);
      }
      return std::max(by_speed, w);
    };
    // A turning triangle against a fixed one: the plane normal to their
    // nearest pair's line through the fixed one's farthest vertex.
    auto triangles_window = [&](const Triangle3& moving, const Triangle3& fixed) {
      Vec3 pm, pf;
      triangle_triangle_nearest(moving, fixed, pm, pf);
      const Vec3 d = pm - pf;
      if (!(d.norm() > 0)) return 0.0;
      const Vec3 n = d.normalized();
      return turning.above(moving, 0.0, n, std::max({n.dot(fixed[0]), n.dot(fixed[1]), n.dot(fixed[2])}), margin);
    };
    // A turning triangle against the solid: the plane along separating_normal().
    auto triangle_solid_window = [&](const Triangle3& moving) {
      const Pose& P = pb.shapes[0].offset;
      const Vec3 n = separating_normal(moving, pb.shapes[0], P);
      if (!(n.norm() > 0)) return 0.0;
      return turning.above(moving, 0.0, n, solid_support(pb.shapes[0], P, n), margin);
    };
    auto world = [&](const Triangle3& t) { return Triangle3{world_a(t[0]), world_a(t[1]), world_a(t[2])}; };
    search_stack.clear();
    {
      const int nb = solid ? -1 : 0;
      const double v = node_speed(0, nb), k = bound(0, nb, v);
      if (!skip(k)) search_stack.push_back({0, nb, v, k});
    }
    const Eigen::Matrix3d to_solid = at.R.transpose();
    while (!search_stack.empty()) {
      const Search s = search_stack.back();
      search_stack.pop_back();
      if (skip(s.key)) continue;  // best may have dropped since it was pushed
      const CoverNode& A = pa.cover[s.na];
      const int kb = s.nb < 0 ? 0 : pb.cover[s.nb].children;
      if (A.children == 0 && kb == 0) {
        // Triangle pairs: the balls' bound first, then the distance.
        moved.clear();
        moved_balls.clear();
        if (s.nb >= 0) {
          const CoverNode& B = pb.cover[s.nb];
          for (int t = B.first_triangle; t < B.first_triangle + B.triangles; ++t) {
            const Triangle3& x = pb.cover_triangles[t];
            moved.push_back({rel.R * x[0] + rel.p, rel.R * x[1] + rel.p, rel.R * x[2] + rel.p});
            moved_balls.push_back(triangle_ball(moved.back()));
          }
        }
        for (int t = A.first_triangle; t < A.first_triangle + A.triangles; ++t) {
          const Triangle3& ta = pa.cover_triangles[t];
          double d;
          if (s.nb < 0 && pb.floor) {  // a triangle's lowest point is a vertex
            d = std::min({up.dot(ta[0]), up.dot(ta[1]), up.dot(ta[2])}) + above;
            if (!(d > margin)) return false;
            const double by_speed = ratio(d - margin, s.v);
            best = std::min(best, turn_a && std::min(by_speed, H) < best ? combine(by_speed, solid_window(Vec3::Zero(), world(ta), 0.0)) : by_speed);
            continue;
          }
          if (s.nb < 0) {
            const CoverSphere ball = triangle_ball(ta);
            const double by_ball = ratio(ball_primitive_distance(ball.centre, ball.radius, pb.shapes[0], at) - margin, s.v);
            const Vec3 cw = world_a(ball.centre);
            if (turn_a ? skip(std::min(by_ball, H)) || skip(combine(by_ball, solid_window(cw, std::array<Vec3, 1>{cw}, ball.radius))) : skip(by_ball)) continue;
            const Triangle3 local{to_solid * (ta[0] - at.p), to_solid * (ta[1] - at.p), to_solid * (ta[2] - at.p)};
            if (pb.shapes[0].kind == CollisionShape::Kind::Cylinder) {  // the capsule's bound first: GJK only where it matters
              const CylinderDistance cd = triangle_cylinder_distance(local, pb.shapes[0].radius, pb.shapes[0].length);
              if (!cd.exact && cd.distance > margin && skip(ratio(cd.distance - margin, s.v))) continue;
            }
            d = triangle_solid_distance(local, pb.shapes[0]);
            if (!(d > margin)) return false;
            const double by_speed = ratio(d - margin, s.v);
            best = std::min(best, turn_a && std::min(by_speed, H) < best ? combine(by_speed, triangle_solid_window(world(ta))) : by_speed);
            continue;
          }
          const CoverSphere ba = triangle_ball(ta);
          const Vec3 n = (ta[1] - ta[0]).cross(ta[2] - ta[0]).normalized();
          for (size_t m = 0; m < moved.size(); ++m) {
            const Triangle3& tb = moved[m];
            const CoverSphere& bb = moved_balls[m];
            double by_balls = ratio((ba.centre - bb.centre).norm() - ba.radius - bb.radius - margin, s.v);
            if (turn_a || turn_b) {
              by_balls = std::min(by_balls, H);
              if (skip(by_balls)) continue;
              const Vec3 wa = world_a(ba.centre), wb = world_a(bb.centre);
              by_balls = std::max(by_balls, turn_a ? turning.balls(wa, ba.radius, wb, bb.radius, margin) : turning.balls(wb, bb.radius, wa, ba.radius, margin));
            }
            if (skip(by_balls)) continue;
            if (!turn_a && !turn_b && n.allFinite() && skip(ratio(gap_along(n, ta, tb) - margin, s.v))) continue;  // the gap along a's normal bounds it too
            d = triangle_triangle_distance(ta, tb);
            if (!(d > margin)) return false;
            const double by_speed = ratio(d - margin, s.v);
            if (!(std::min(by_speed, H) < best)) continue;
            if (turn_a) best = std::min(best, combine(by_speed, triangles_window(world(ta), world(tb))));
            else if (turn_b) best = std::min(best, combine(by_speed, triangles_window(world(tb), world(ta))));
            else best = by_speed;
          }
        }
        continue;
      }
      // Split the larger ball; children nearest (smallest bound) popped first.
      const bool split_a = kb == 0 || (A.children > 0 && A.sphere.radius >= pb.cover[s.nb].sphere.radius);
      const CoverNode& n = split_a ? A : pb.cover[s.nb];
      const size_t mark = search_stack.size();
      for (int c = n.first_child; c < n.first_child + n.children; ++c) {
        const int na = split_a ? c : s.na, nb = split_a ? s.nb : c;
        const double v = std::min(s.v, node_speed(na, nb)), k = bound(na, nb, v);
        if (!skip(k)) search_stack.push_back({na, nb, v, k});
      }
      std::sort(search_stack.begin() + mark, search_stack.end(), [](const Search& x, const Search& y) { return x.key > y.key; });
    }
    r = std::max(0.0, std::min(best, skipped));
    return true;
  }

  // The window H the speed bounds are taken on: the certified radius is at
  // most H, and the bounds — and the node pairs the search visits — grow
  // with H. Twice the pair's last radius: on the benchmark pose 1.25, 1.5,
  // 2.2, 3 and 5 times took 1.1–3.5× as long (docs/performance.md). A
  // radius far below its window is computed again on a window twice it.
  std::vector<double> last_radius;
  bool query_triangles(int i, double psi, const PartPoses& poses, double& r) {
    double H = last_radius[i] > 0 ? std::min(kWholeCircle, 2 * last_radius[i]) : 0.5;
    for (int tries = 0;; ++tries) {
      if (!triangles(i, poses, psi, H, r)) return false;
      // r = 0: a speed bound is +∞ on the window (a singular q2 = 0 or
      // q6 = 0 inside it): narrower windows until it is finite.
      if (r > 0 ? tries >= 2 || !(r < H / 8) : H < 1e-12) break;
      H = r > 0 ? 2 * r : H / 16;
    }
    ++bound_queries;
    last_radius[i] = r;
    return true;
  }

  // Certifies pair i at ψ: false when it is within padding (a collision),
  // else r, the certified radius. Cheap first: the covers' lower bounds
  // alone, accepted when their radius is at least `cheap_ratio` of what any
  // exact distance could give; otherwise FCL's distance of the two parts,
  // a lower bound of every sphere pair's too.
  bool query(int i, double psi, const PartPoses& poses, double& r) {
    const double margin = scene.env.padding_m + slack[i];
    if (mesh_pair[i]) return query_triangles(i, psi, poses, r);
    const CheckedPair& p = scene.pairs[i];
    const bool floor = scene.parts[p.b].floor;
    double d = -kInf;
    if (floor) {
      d = pair_distance(scene, p, poses) - margin;  // exact from the support points, no FCL
      ++bound_queries;
      if (!(d > 0)) return false;
    }
    make_entries(i, poses, psi, d);
    if (!floor) {
      double lb = kInf, ub = kInf;
      for (const Entry& e : entries) lb = std::min(lb, e.D), ub = std::min(ub, e.D + e.span);
      // The covers may touch: FCL's collision test first (it stops at the
      // first contact, where a distance of overlapping meshes and primitives
      // is the slowest query of all).
      if (!(lb > 0) && scene.env.padding_m == 0) {
        ++queries;
        if (pair_touches(scene, p, poses)) return false;
      }
      if (lb > 0) {
        const double r_cheap = radius(i, psi, entries);
        best = entries;  // the most an exact distance could give
        for (Entry& e : best) e.D = std::max(e.D, ub);
        if (r_cheap >= opt.cheap_ratio * radius(i, psi, best)) {
          ++bound_queries;
          r = r_cheap;
          return true;
        }
      }
      d = pair_distance(scene, p, poses, kInf, opt.rel_err);
      ++queries;
      if (opt.rel_err > 0 && d < opt.exact_below_m + scene.env.padding_m && !exact[i]) {  // near: the exact distance
        d = pair_distance(scene, p, poses);
        ++queries;
      }
      d -= margin;
      if (!(d > 0)) return false;
      make_entries(i, poses, psi, d);
    }
    r = radius(i, psi, entries);
    return true;
  }

  // A certificate |ψ − ψ_c| ≤ r holds on both sides of ψ_c, but the march
  // only moves up: centred ahead of ψ, at ψ + kAhead·r' (r' the pair's last
  // radius), one query covers ψ and reaches up to ψ_c + r instead of ψ + r
  // when r ≥ kAhead·r'. Otherwise (the radius shrinks: a contact ahead, or
  // a collision at ψ_c, which says nothing of ψ) ψ itself is queried, its
  // certificate joined with the one ahead when the two overlap, and the
  // next query of the pair is centred on ψ.
  static constexpr double kAhead = 0.5;
  std::vector<double> ahead_radius;  // per pair: the last radius, 0 while look-ahead is off
  bool certify(int i, double psi, const PartPoses& poses, Cert& c) {
    double r = 0, rc = 0, pc = psi;
    if (turning_pair(i)) {  // a certificate ahead of ψ only
      if (!query(i, psi, poses, r)) return false;
      c.lo = psi, c.hi = psi + r;
      return true;
    }
    bool ahead_ok = false;
    if (ahead_radius[i] > 0) {
      pc = psi + kAhead * ahead_radius[i];
      ahead_ok = query(i, pc, part_poses(scene, joints_at(scene.robot, forms, pc, gc).q), rc);
      if (ahead_ok && rc >= pc - psi) {
        c.lo = pc - rc, c.hi = pc + rc;
        ahead_radius[i] = rc;
        return true;
      }
    }
    if (!query(i, psi, poses, r)) return false;
    c.lo = psi - r, c.hi = psi + r;
    if (ahead_ok && c.hi >= pc - rc) c.hi = std::max(c.hi, pc + rc);
    ahead_radius[i] = ahead_radius[i] > 0 ? 0 : r;
    return true;
  }

  // A window of pair i certified in this or a configuration that shares
  // the pair's motion (PoseShare), holding ψ: into c.
  bool shared_window(int i, double psi, Cert& c) const {
    const Interval* v = window_holding(share.windows[i][share_key[i]], psi);
    if (v) c.lo = v->lo, c.hi = v->hi;
    return v != nullptr;
  }
  void keep_window(int i, const Cert& c) {
    if (shares[i]) add_window(share.windows[i][share_key[i]], {c.lo, c.hi});
  }

  struct Eval {
    bool free = true;
    double back = -kInf, reach = kInf;
    int colliding = -1;
    int closest = -1;  // smallest certificate reach among pairs
  };

  Eval eval(double psi) {
    Eval e;
    bool have_poses = false;
    PartPoses poses;
    auto ensure = [&] {
      if (!have_poses) {
        poses = part_poses(scene, joints_at(scene.robot, forms, psi, gc).q);
        have_poses = true;
      }
    };
    double closest_reach = kInf;
    const int n = static_cast<int>(scene.pairs.size());
    for (int k = -1; k < n; ++k) {
      const int i = k < 0 ? hint : k;
      if (i < 0 || (k >= 0 && i == hint)) continue;
      Cert& c = cert[i];
      if (c.static_pair && share.statics[i] >= 0) {
        if (share.statics[i] == 1) {
          e.free = false;
          e.colliding = i;
          return e;
        }
        continue;
      }
      if (c.lo <= psi && psi < c.hi) {  // a certificate ending at ψ gives no step: renew it
        e.back = std::max(e.back, c.lo);
        if (c.hi < closest_reach) closest_reach = c.hi, e.closest = i;
        e.reach = std::min(e.reach, c.hi);
        continue;
      }
      ensure();
      bool ok;
      if (c.static_pair) {
        // Speed 0: triangles() only looks at the node pairs whose balls overlap, down to a triangle pair within margin.
        double r;
        ok = mesh_pair[i] ? triangles(i, poses, psi, kWholeCircle, r)
                          : pair_distance(scene, scene.pairs[i], poses) - scene.env.padding_m - slack[i] > 0;
        ++queries;
        share.statics[i] = ok ? 0 : 1;
        c.lo = psi - kWholeCircle, c.hi = psi + kWholeCircle;
      } else if (shared_window(i, psi, c)) {
        ok = true;
      } else {
        ok = certify(i, psi, poses, c);
        if (ok) keep_window(i, c);
      }
      if (!ok) {
        c.lo = 1, c.hi = 0;
        e.free = false;
        e.colliding = i;
        hint = i;
        return e;
      }
      e.back = std::max(e.back, c.lo);
      if (c.hi < closest_reach) closest_reach = c.hi, e.closest = i;
      e.reach = std::min(e.reach, c.hi);
    }
    return e;
  }

  bool free_at(double psi) {
    // Inside a blocked arc: the pair that collided last, by FCL's (faster)
    // collision test first.
    if (hint >= 0 && scene.env.padding_m == 0 && !cert[hint].static_pair) {
      ++queries;
      if (pair_touches(scene, scene.pairs[hint], part_poses(scene, joints_at(scene.robot, forms, psi, gc).q))) {
        events.push_back({psi, hint, false});
        return false;
      }
    }
    const Eval e = eval(psi);
    if (!e.free) events.push_back({psi, e.colliding, false});
    return e.free;
  }

  // A window [ψ, ψ + h] where pair `hint` certainly stays in collision: a
  // vertex of the moving part at depth p inside a primitive obstacle stays
  // inside while the part's points move less than p (h·V(h) ≤ p, V the
  // body's speed bound of motion_bound.hpp); 0 when nothing is known.
  double stays_blocked(double psi) {
    if (hint < 0 || cert[hint].static_pair) return 0;
    const CheckedPair& p = scene.pairs[hint];
    const int body = moving_body[p.a];
    if (body < 0 || scene.parts[p.b].body >= 0) return 0;
    std::vector<Interval>& known = share.blocked[hint][share_key[hint]];
    if (const Interval* v = window_holding(known, psi)) return v->hi - psi;
    const double depth = penetration_depth(scene, p, part_poses(scene, joints_at(scene.robot, forms, psi, gc).q));
    if (!(depth > 0)) return 0;
    double h = depth / mb.speed(body, psi, 0);
    for (int it = 0; it < 8 && !(h * mb.speed(body, psi, h) <= depth); ++it) h *= 0.5;
    if (!(h * mb.speed(body, psi, h) <= depth)) return 0;
    if (shares[hint]) add_window(known, {psi, psi + h});
    return h;
  }

  // From a blocked ψ, the first free ψ found (≤ hi), or NaN.
  double find_exit(double from, double hi) {
    double a = from;
    for (;;) {
      if (a >= hi) return std::nan("");
      const double deep = stays_blocked(a);
      if (deep > opt.blocked_step_rad) {  // in collision all the way: no free gap skipped
        a += deep;
        continue;
      }
      const double b = std::min(a + opt.blocked_step_rad, hi);
      if (!free_at(b)) {
        a = b;
        continue;
      }
      double lo = a, up = b;
      while (up - lo > 0.25 * opt.tolerance_rad) {
        const double m = 0.5 * (lo + up);
        if (free_at(m)) up = m;
        else lo = m;
      }
      return up;
    }
  }

  void march(double lo, double hi, IntervalSet& free) {
    auto add_free = [&](double a, double b) {
      if (b < a) return;
      if (!free.empty() && a <= free.back().hi) free.back().hi = std::max(free.back().hi, b);
      else free.push_back({a, b});
    };
    const double tol = opt.tolerance_rad;
    double psi = lo, prev_step = kInf, sampled_free_until = -kInf;
    // Leaving a blocked arc: `a` collides, the free side starts within
    // tolerance/4 after it. Certification restarts tolerance/2 past `a`
    // (still within tolerance of the collision), where the clearance is
    // already large enough for steps that grow instead of crawling.
    // Leaving a blocked arc at `exit` (free, a collision within
    // tolerance/4 before it): certification restarts tolerance/4 later,
    // still within tolerance/2 of that collision, where the clearance lets
    // the steps grow instead of crawling out of the contact.
    auto leave = [&](double exit) {
      for (;;) {
        const double start = std::min(hi, exit + 0.25 * tol);
        if (free_at(start)) return start;
        exit = find_exit(start, hi);
        if (std::isnan(exit)) return exit;
      }
    };
    for (;;) {
      const Eval e = eval(psi);
      if (!e.free) {
        events.push_back({psi, e.colliding, false});
        const double exit = find_exit(psi, hi);
        if (std::isnan(exit)) return;
        psi = leave(exit);
        if (std::isnan(psi)) return;
        prev_step = 0;
        continue;
      }
      const double b = std::min(hi, e.reach);
      add_free(std::max(lo, e.back), b);
      if (b >= hi) return;
      const double step = b - psi;
      const bool approaching = step < 0.25 * tol && step <= prev_step;
      if (step > 1e-10 && (!approaching || psi < sampled_free_until)) {
        prev_step = step;
        psi = b;
        continue;
      }
      if (step <= 1e-10) {
        // No progress: a graze (clearance → 0 without contact) or a singular
        // q2 = 0 / q6 = 0 crossing. Skip a quarter tolerance, left blocked.
        events.push_back({b, e.closest, true});
        psi = std::min(hi, b + 0.25 * tol);
        prev_step = 0;
        continue;
      }
      // Steps shrink below tolerance: a contact ahead? Probe half a tolerance on.
      const double p = std::min(hi, psi + 0.5 * tol);
      const Eval ep = eval(p);
      if (ep.free) {  // not yet: keep certifying (small steps) up to p
        sampled_free_until = p;
        prev_step = step;
        psi = b;
        continue;
      }
      events.push_back({p, ep.colliding, false});
      const double exit = find_exit(p, hi);
      if (std::isnan(exit)) return;
      psi = leave(exit);
      if (std::isnan(psi)) return;
      prev_step = 0;
    }
  }
};

}  // namespace

CollisionArcs configuration_free_arcs(const CollisionScene& scene, const SwivelForms& forms, const IntervalSet& limits, int gc,
                                      const FreeArcOptions& options, size_t* queries, size_t* bound_queries) {
  PoseShare share;
  return configuration_free_arcs(scene, forms, limits, gc, options, share, queries, bound_queries);
}

CollisionArcs configuration_free_arcs(const CollisionScene& scene, const SwivelForms& forms, const IntervalSet& limits, int gc,
                                      const FreeArcOptions& options, PoseShare& share, size_t* queries,
                                      size_t* bound_queries) {
  CollisionArcs out;
  out.limits = limits;
  Marcher m(scene, forms, gc, options, share);
  for (const Interval& iv : limits) m.march(iv.lo, iv.hi, out.free);
  if (queries) *queries += m.queries;
  if (bound_queries) *bound_queries += m.bound_queries;
  // Blocked arcs: the limit arcs minus the free ones, with the pairs met there.
  const IntervalSet blocked = intersect(limits, complement(out.free));
  std::sort(m.events.begin(), m.events.end(), [](const auto& x, const auto& y) { return x.psi < y.psi; });
  for (const Interval& iv : blocked) {
    if (iv.width() <= 0) {
      // complement() keeps the shared end points of free arcs: not blocked.
      bool inside_free = false;
      for (const Interval& f : out.free) inside_free |= f.contains(iv.lo);
      if (inside_free) continue;
    }
    BlockedArc a;
    a.psi = iv;
    const double slack = options.tolerance_rad;
    int grazing_pair = -1;
    for (const auto& ev : m.events) {
      if (ev.psi < iv.lo - slack || ev.psi > iv.hi + slack || ev.pair < 0) continue;
      if (ev.grazing) {
        if (grazing_pair < 0) grazing_pair = ev.pair;
        continue;
      }
      const auto names = std::make_pair(scene.name(scene.pairs[ev.pair].a), scene.name(scene.pairs[ev.pair].b));
      if (std::find(a.pairs.begin(), a.pairs.end(), names) == a.pairs.end()) a.pairs.push_back(names);
    }
    if (a.pairs.empty() && grazing_pair >= 0) {
      a.grazing = true;
      a.pairs.emplace_back(scene.name(scene.pairs[grazing_pair].a), scene.name(scene.pairs[grazing_pair].b));
    }
    if (!a.pairs.empty()) a.a = a.pairs[0].first, a.b = a.pairs[0].second;
    out.collisions.push_back(std::move(a));
  }
  return out;
}

FreeArcs free_arcs(const CollisionScene& scene, const SwivelForms& forms, const FeasibleArcs& limits, const FreeArcOptions& options) {
  FreeArcs out;
  out.reach = forms.reach;
  if (forms.reach != Reach::Ok) return out;
  PoseShare share;  // the pairs that do not move, queried once for all 8, and the windows two configurations share
  for (int gc = 0; gc < 8; ++gc) {
    out.gc[gc] = configuration_free_arcs(scene, forms, select(limits.gc[gc], options.joints), gc, options, share, &out.distance_queries,
                                         &out.bound_queries);
    out.union_free = unite(out.union_free, out.gc[gc].free);
  }
  return out;
}

}  // namespace swivel
