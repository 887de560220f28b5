// Seed 000's maps of realisable paths over the x–z plane (§5.2.3, figs.
// 18–25): the path is placed at every cell and classified.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/core/parallel.hpp"
#include "analysis/redundancy/intervals.hpp"
#include "analysis/studies/path.hpp"
#include "analysis/model/robot.hpp"
#include "analysis/kinematics/ik.hpp"
#include "analysis/studies/feasibility.hpp"

namespace swivel {

// nx × nz cell centres from x0..x1 and z0..z1 (inclusive; one cell when n = 1).
struct Grid {
  double x0 = 0, x1 = 0, z0 = 0, z1 = 0;
  int nx = 1, nz = 1;
  double x(int i) const { return nx > 1 ? x0 + (x1 - x0) * i / (nx - 1) : x0; }
  double z(int j) const { return nz > 1 ? z0 + (z1 - z0) * j / (nz - 1) : z0; }
  int cells() const { return nx * nz; }
  int index(int i, int j) const { return j * nx + i; }  // row j (z), column i (x)
};

enum class Cell : std::uint8_t {
  Feasible = 0,          // every path point has IK within the limits
  OutsideWorkspace = 1,  // some point is out of reach (exact wrist test)
  JointLimits = 2,       // all reachable, but the joint limits fail
  // Issue 15, with an environment or constraints: some point has ψ within
  // the limits, but none of its sampled ψ (the arcs' midpoints and the 1°
  // grid) is clear of collisions (within min_clearance_m) ...
  Collision = 3,
  // ... or clear but below the conditioning floor (min_condition).
  Constraint = 4,
};
const char* cell_name(Cell c);  // "feasible", "outside_workspace", "joint_limits", "collision", "constraint"

struct FeasibilityMaps {
  Grid grid;
  std::vector<double> psi;                 // swivel ψ of each fixed-ψ map
  std::vector<std::vector<Cell>> at_psi;   // [ψ][cell]: one configuration, that ψ, every point
  std::vector<Interval> bands;             // swivel ψ bands (may wrap: lo > hi means across ±π)
  std::vector<std::vector<Cell>> band;     // [band][cell]: every ψ of the band feasible at every point
  std::vector<Cell> some_psi;              // every point feasible for some ψ (ψ may change)
  std::vector<Cell> constant_psi;          // one constant ψ feasible along the whole path
  // Seed 000's sphere-shell test (eq. (94), on the flange position) against
  // the exact wrist-reach test: 1 where some path point fails it.
  std::vector<std::uint8_t> shell_outside, reach_outside;
  int shell_reach_disagreements = 0;
};

// `configurations`: a cell is feasible when one of them is (no change of
// configuration along the path). With `feasibility` active, every map tests
// its states exactly (feasibility.hpp): a fixed-ψ map at its ψ, the band
// map on its 1° grid, the some-ψ and constant-ψ maps on the arcs'
// midpoints and the 1° grid within them; `robot` carries any limit margin.
FeasibilityMaps feasibility_maps(const Robot& robot, const Path& path, const std::vector<int>& configurations,
                                 PsiReference ref, const Grid& grid, const std::vector<double>& psi,
                                 const std::vector<Interval>& bands,
                                 const std::function<void(int, int)>& progress = {},
                                 const ParallelOptions& parallel = {}, const Feasibility& feasibility = {});

// Seed 000 eq. (94): d_se² < ‖p − (0, 0, d_bs)‖² ≤ (d_se + d_ew)².
bool inside_sphere_shell(const Robot& robot, const Vec3& p);

}  // namespace swivel
