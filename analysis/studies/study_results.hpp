// Everything a study computes: maps, the profile placement's optimum and
// constant-ψ comparisons, the plan, the best placement. The CLI writes it
// as CSV/JSON; the report draws it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/core/parallel.hpp"
#include "analysis/studies/optimal_psi.hpp"
#include "analysis/studies/placement.hpp"
#include "analysis/studies/study.hpp"

namespace swivel {

struct ConstantPsiProfile {
  double psi = 0;  // swivel ψ
  int gc = 0;      // the allowed configuration with the best Σ where feasible
  std::vector<std::optional<double>> metric;  // per point
};

// The path at one placement: the pointwise optimum, the constant-ψ
// comparisons, the plan and the best constant ψ (seed 000 figs. 26–30,
// seed 001 §4.5).
struct ProfileResults {
  double x_m = 0, z_m = 0;
  Path path;
  PathAnalysis analysis;
  std::vector<PointOptimum> optimum;
  double optimum_speed_ratio = 0;  // the pointwise optimum's worst step (may exceed 1)
  std::vector<ConstantPsiProfile> constant;
  Plan plan;
  Plan best_constant;
};

ProfileResults profile_at(const Study& study, double x_m, double z_m);

struct StudyResults {
  FeasibilityMaps maps;
  ProfileResults profile;  // at the study's profile placement
  std::optional<Placement> placement;
  std::optional<ProfileResults> best_profile;  // at the best placement, when there is one
  // With an environment or constraints (issue 15): the same as the seeds
  // posed them, joint limits only, for the report's side-by-side views.
  std::optional<FeasibilityMaps> maps_as_posed;
  std::optional<ProfileResults> profile_as_posed;
  std::optional<Placement> placement_as_posed;
  std::optional<ProfileResults> best_profile_as_posed;
  // Wall time of each stage, seconds.
  double maps_s = 0, profile_s = 0, placement_s = 0;
};

// The study as the seeds posed it: joint limits only (no environment, no constraints).
Study as_posed(const Study& study);

// `progress(stage, done, total)` reports the long stages ("maps", "placement");
// `parallel`: their thread count.
StudyResults run_study(const Study& study,
                       const std::function<void(const std::string&, int, int)>& progress = {},
                       const ParallelOptions& parallel = {});

}  // namespace swivel
