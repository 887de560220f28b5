#include "meshes/collision/pose_share.hpp"

#include <algorithm>

namespace swivel {

int shared_mask(int body_a, int body_b) {
  // In the world: bodies 1, 2 move with q1, q2 (bits 1, 2); bodies 3, 4 with
  // ⁰R₃ and q4, which the shoulder flip keeps (bit 2); bodies 5, 6 with
  // q5, q6 (bits 2, 4); the base, flange, tool, obstacles and floor not at all.
  auto world = [](int body) { return body >= 1 && body <= 2 ? 3 : body >= 3 && body <= 4 ? 2 : body >= 5 && body <= 6 ? 6 : 0; };
  int mask = world(body_a) | world(body_b);
  if (body_a < 0 || body_b < 0) return mask;
  // Relative to each other: the joints between them, q1–q3 (bits 1, 2), q4
  // (bit 2), q5–q7 (bits 2, 4). Invariant under the flips outside either
  // set, the pair is invariant under those outside both.
  int ca = body_a == kToolBody ? 7 : body_a, cb = body_b == kToolBody ? 7 : body_b;
  if (ca > cb) std::swap(ca, cb);
  int chain = 0;
  for (int j = ca + 1; j <= cb; ++j) chain |= j <= 3 ? 3 : j == 4 ? 2 : 6;
  return mask & chain;
}

const Interval* window_holding(const std::vector<Interval>& windows, double psi) {
  auto it = std::upper_bound(windows.begin(), windows.end(), psi, [](double x, const Interval& v) { return x < v.lo; });
  for (int k = 0; k < 4 && it != windows.begin(); ++k) {
    --it;
    if (psi < it->hi) return &*it;
  }
  return nullptr;
}

void add_window(std::vector<Interval>& windows, const Interval& v) {
  windows.insert(std::upper_bound(windows.begin(), windows.end(), v.lo, [](double x, const Interval& u) { return x < u.lo; }), v);
}

const MotionBound& motion_of(PoseShare& share, const CollisionScene& scene, const SwivelForms& forms, int gc) {
  std::optional<MotionBound>& m = share.motion[(gc & 2) ? 1 : 0];
  if (!m) m = motion_bound(scene, forms, gc);
  return *m;
}

}  // namespace swivel
