#include "analysis/symmetric_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

// The method (Golub & Van Loan, "Matrix Computations", 4th ed., §8.5).
//
// One Jacobi rotation in the plane (p, q), J = [[c, s], [−s, c]] on rows and
// columns p, q, turns A into JᵀAJ with a'_pq = 0 (Algorithm 8.5.1,
// sym.schur2):
//   d = a_qq − a_pp,  t = tan φ = sgn(d)·2a_pq / (|d| + √(d² + 4a_pq²)),
//   c = 1/√(1 + t²),  s = t·c,  a'_pp = a_pp − t·a_pq,  a'_qq = a_qq + t·a_pq,
// with |φ| ≤ π/4, the smaller of the two annihilating angles (needed for
// convergence; sgn(0) = +1). Written without the division by a_pq: with
// r = √(d² + 4a_pq²) and u = |d| + r, 1 + t² = 2r·u/u², so
//   c = u/√(2r·u),  s = sgn(d)·2a_pq/√(2r·u),  t = sgn(d)·2a_pq/u.
// Late in the iteration the angles are small: for |x| < 1e-2, x = 2a_pq/d,
// the series t = x/2 − x³/8 + x⁵/16 − 5x⁷/128 (truncation < 6e-18
// relative) and c = 1 − t²/2 + 3t⁴/8 − 5t⁶/16 (< 1e-19) need one division
// and no square root.
//
// Ordering: the parallel ("round-robin", circle) ordering of GVL §8.5.5 for
// n = 6: index 5 stays, 0…4 move round; each of the 5 steps of a sweep
// rotates 3 disjoint pairs. Their angles depend only on their own 2×2
// diagonal blocks, so the three are computed side by side (independent
// square-root/division chains: the CPU overlaps them), then applied as one
// orthogonal similarity: the 2×2 off-diagonal blocks between pairs k and l
// become J_kᵀ B J_l. Every pair is rotated once per sweep. With |φ| ≤ π/4
// the cyclic and parallel orderings converge, quadratically near the end
// (GVL §8.5.3–8.5.5).
//
// Threshold: a pair with |a_pq| ≤ 1e-20·‖A‖_F is not rotated (its share of
// the off-diagonal norm is far below the stopping tolerance; this also keeps
// a_pq = d = 0 away from 0/0).
//
// Convergence test, before each sweep: off(A) = (2·Σ_{i<j} a_ij²)^½ ≤
// 1e-15·‖A‖_F. Then each diagonal entry is within off(A) of an eigenvalue
// (Weyl) and ‖V diag(A) Vᵀ − A₀‖_F ≤ off(A) plus the rounding of the
// rotations (a few ε·‖A‖ per sweep). For J Jᵀ of the iiwa 7 at random q
// within the limits: 4–5 sweeps (3 for a few).
//
// Scaling: when the largest |a_ij| is outside [1e-100, 1e100], A is scaled
// by a power of two (exact) into it first, so that d² + 4a_pq² neither
// overflows nor underflows for the pairs above the threshold, and the
// eigenvalues are scaled back.

namespace swivel {
namespace {

// The steps must inline into the sweep loop (the pairs are compile-time
// constants there; a call per step would cost as much as the step).
#if defined(__GNUC__)
#define SWIVEL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define SWIVEL_ALWAYS_INLINE inline
#endif

struct Rotation {
  double c = 1, s = 0, t = 0;
};

constexpr double kSkip = 1e-20;        // × ‖A‖_F: pairs not rotated
constexpr double kStop = 1e-15;        // × ‖A‖_F: off-diagonal norm at stop
constexpr double kSmallAngle = 1e-2;   // |2a_pq/d| below: series for t, c

inline Rotation rotation_full(double app, double aqq, double apq) {
  const double d = aqq - app;
  const double r = std::sqrt(d * d + 4.0 * apq * apq);
  const double u = std::abs(d) + r;
  const double h = 1.0 / std::sqrt(2.0 * r * u);
  const double y = std::copysign(2.0, d) * apq;
  return {u * h, y * h, y / u};
}

inline Rotation rotation_small(double app, double aqq, double apq) {
  const double x = 2.0 * apq / (aqq - app), x2 = x * x;
  const double t = 0.5 * x * (1.0 - x2 * (0.25 - x2 * (0.125 - x2 * (5.0 / 64.0))));
  const double t2 = t * t;
  const double c = 1.0 - t2 * (0.5 - t2 * (0.375 - t2 * (5.0 / 16.0)));
  return {c, t * c, t};
}

inline bool is_small(double app, double aqq, double apq) {
  return std::abs(2.0 * apq) < kSmallAngle * std::abs(aqq - app);
}

// The state of one problem: the upper triangle a[i][j] (i ≤ j) of the
// current matrix, V by columns (v[j] = column j), the counters.
template <int N>
struct Jacobi {
  double a[N][N];
  double v[N][N];
  double scale = 1;     // A = scale · (the matrix iterated on)
  double skip = 0;      // |a_pq| ≤ skip: not rotated
  double stop2 = 0;     // Σ_{i<j} a_ij² ≤ stop2: converged
  int sweeps = 0;
  bool done = false;

  explicit Jacobi(const Eigen::Matrix<double, N, N>& A0) {
    double m = 0;
    for (int i = 0; i < N; ++i)
      for (int j = i; j < N; ++j) {
        a[i][j] = 0.5 * (A0(i, j) + A0(j, i));
        m = std::max(m, std::abs(a[i][j]));
      }
    if (std::isfinite(m) && m > 0 && (m < 1e-100 || m > 1e100)) scale = std::ldexp(1.0, std::ilogb(m));
    const double inv = 1.0 / scale;
    double fro2 = 0;
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j) v[j][i] = i == j ? 1.0 : 0.0;
      for (int j = i; j < N; ++j) {
        a[i][j] *= inv;
        fro2 += (i == j ? 1.0 : 2.0) * a[i][j] * a[i][j];
      }
    }
    if (!std::isfinite(fro2)) {  // a NaN or ±∞ entry: no decomposition
      for (int i = 0; i < N; ++i) a[i][i] = std::numeric_limits<double>::quiet_NaN();
      done = true;
      return;
    }
    skip = kSkip * std::sqrt(fro2);
    stop2 = 0.5 * kStop * kStop * fro2;
    check();
  }

  void check() {
    double off = 0;
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j) off += a[i][j] * a[i][j];
    done = !(off > stop2) || sweeps >= kJacobiMaxSweeps;
  }

  double& at(int i, int j) { return i < j ? a[i][j] : a[j][i]; }

  // Columns p, q of V ← V·J.
  void rotate_v(int p, int q, const Rotation& g) {
    for (int r = 0; r < N; ++r) {
      const double x = v[p][r], y = v[q][r];
      v[p][r] = g.c * x - g.s * y;
      v[q][r] = g.s * x + g.c * y;
    }
  }

  // The 2×2 block of pair (p, q) after its rotation.
  Rotation rotate_diagonal(int p, int q, bool small) {
    const double apq = a[p][q];
    Rotation g;
    if (std::abs(apq) > skip) g = small ? rotation_small(a[p][p], a[q][q], apq) : rotation_full(a[p][p], a[q][q], apq);
    a[p][p] -= g.t * apq;
    a[q][q] += g.t * apq;
    a[p][q] = 0;
    return g;
  }

  void end_sweep() {
    ++sweeps;
    check();
  }
};

// n = 6, round R of the circle ordering: pairs {5, R} and {R−k, R+k} mod 5.
struct Pair {
  int p, q;
};
constexpr Pair kRounds6[5][3] = {{{0, 5}, {1, 4}, {2, 3}},
                                 {{1, 5}, {0, 2}, {3, 4}},
                                 {{2, 5}, {1, 3}, {0, 4}},
                                 {{3, 5}, {2, 4}, {0, 1}},
                                 {{4, 5}, {0, 3}, {1, 2}}};

template <int R>
SWIVEL_ALWAYS_INLINE void round6(Jacobi<6>& J) {
  constexpr Pair P[3] = {kRounds6[R][0], kRounds6[R][1], kRounds6[R][2]};
  bool small = true;  // one branch for the three: & and |, not && and ||
  for (int k = 0; k < 3; ++k) {
    const int p = P[k].p, q = P[k].q;
    small &= static_cast<bool>(int(is_small(J.a[p][p], J.a[q][q], J.a[p][q])) | int(!(std::abs(J.a[p][q]) > J.skip)));
  }
  Rotation g[3];
  for (int k = 0; k < 3; ++k) g[k] = J.rotate_diagonal(P[k].p, P[k].q, small);
  // Off-diagonal blocks between pairs k < l: B ← J_kᵀ B J_l.
  for (int k = 0; k < 3; ++k)
    for (int l = k + 1; l < 3; ++l) {
      double& b00 = J.at(P[k].p, P[l].p);
      double& b01 = J.at(P[k].p, P[l].q);
      double& b10 = J.at(P[k].q, P[l].p);
      double& b11 = J.at(P[k].q, P[l].q);
      const Rotation& gk = g[k];
      const Rotation& gl = g[l];
      const double x00 = gl.c * b00 - gl.s * b01, x01 = gl.s * b00 + gl.c * b01;
      const double x10 = gl.c * b10 - gl.s * b11, x11 = gl.s * b10 + gl.c * b11;
      b00 = gk.c * x00 - gk.s * x10;
      b10 = gk.s * x00 + gk.c * x10;
      b01 = gk.c * x01 - gk.s * x11;
      b11 = gk.s * x01 + gk.c * x11;
    }
  for (int k = 0; k < 3; ++k) J.rotate_v(P[k].p, P[k].q, g[k]);
}


// One sweep: the 5 steps of the circle ordering.
SWIVEL_ALWAYS_INLINE void sweep6(Jacobi<6>& J) {
  round6<0>(J);
  round6<1>(J);
  round6<2>(J);
  round6<3>(J);
  round6<4>(J);
  J.end_sweep();
}

// Eigenvalues descending (insertion sort, stable), vectors signed.
template <int N>
SymmetricEigen<N> result(const Jacobi<N>& J) {
  int order[N];
  for (int i = 0; i < N; ++i) {
    int k = i;
    while (k > 0 && J.a[order[k - 1]][order[k - 1]] < J.a[i][i]) {
      order[k] = order[k - 1];
      --k;
    }
    order[k] = i;
  }
  SymmetricEigen<N> e;
  e.sweeps = J.sweeps;
  for (int i = 0; i < N; ++i) {
    const int j = order[i];
    e.values[i] = J.scale * J.a[j][j];
    int big = 0;
    for (int r = 1; r < N; ++r)
      if (std::abs(J.v[j][r]) > std::abs(J.v[j][big])) big = r;
    const double sign = J.v[j][big] < 0 ? -1.0 : 1.0;
    for (int r = 0; r < N; ++r) e.vectors(r, i) = sign * J.v[j][r];
  }
  return e;
}

}  // namespace

SymmetricEigen<6> symmetric_eigen(const Eigen::Matrix<double, 6, 6>& A) {
  Jacobi<6> J(A);
  while (!J.done) sweep6(J);
  return result(J);
}

}  // namespace swivel
