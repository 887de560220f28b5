// The AVX-512 path of the 6×6 Jacobi solver (analysis/symmetric_eigen.cpp):
// sweeps of the same parallel ordering with the whole matrix in vector
// registers and approximate rotations (the method and its error are in
// symmetric_eigen_avx512.cpp). symmetric_eigen() runs it where the CPU has
// AVX-512 and finishes with its own convergence test and final step.
#pragma once

namespace swivel::detail {

// True where this build has the kernel and the CPU runs it (x86-64-v4:
// AVX-512 F, BW, CD, DQ, VL), decided once.
bool jacobi6_avx512_available();

// The limits of symmetric_eigen.cpp's iteration, scaled to the matrix.
struct JacobiLimits {
  double skip = 0;         // pairs with |a_pq| ≤ skip are not rotated
  double stop2 = 0;        // converged when off(A)² = Σ_{i<j} a_ij² ≤ stop2
  double final2 = 0;       // the final step is tried when off(A)² ≤ final2 ...
  double final_theta = 0;  // ... and taken when ‖T‖_F ≤ final_theta
  double final_bound = 0;  // and its eigenvalue bound ≤ final_bound
  double fro = 0;          // ‖A‖_F
  int max_sweeps = 0;      // sweeps left
};

struct JacobiRun {
  int sweeps = 0;     // full sweeps done (≥ 1)
  bool done = false;  // converged, or the final step taken
};

// Sweeps on A (symmetric, both triangles of a; a[j] is row j = column j)
// and V (v[j] = column j) until converged, or until the final first-order
// step of symmetric_eigen.cpp is tried and its bound holds (then taken on
// V), or max_sweeps are done. a and v hold the result (A and V orthogonally
// similar to the input to rounding: V_out = V_in·G, A_out = Gᵀ A_in G, G
// orthogonal). Call only where available().
JacobiRun jacobi6_avx512_sweeps(double (&a)[6][6], double (&v)[6][6], const JacobiLimits& limits);

}  // namespace swivel::detail
