// The best placement of the path over the x–z plane (seed 000 §7, the
// future work the seed proposes): at every cell the planner's plan, scored
// by mean − λ·std of the metric along it.
#pragma once

#include <functional>
#include <vector>

#include "analysis/core/parallel.hpp"
#include "analysis/studies/feasibility_map.hpp"
#include "analysis/studies/planner.hpp"

namespace swivel {

struct PlacementCell {
  bool planned = false;  // a plan exists here
  double score = 0;      // mean − λ·std of the plan's metric
  double mean = 0, stddev = 0, worst = 0;
  int gc = 0;            // the plan's first configuration
};

struct Placement {
  Grid grid;
  double lambda = 1.0;
  std::vector<PlacementCell> cells;
  int best = -1;  // index of the best cell, -1 when no cell has a plan
};

// One cell: the planner's plan along the placed path, scored by
// mean − λ·std of its metric; planned = false where some point is out of
// reach or no plan exists. Each cell is independent of every other, so any
// split of a grid over threads or machines gives the same cells.
PlacementCell score_placement(const Robot& robot, const Path& placed, const std::vector<int>& configurations,
                              PsiReference ref, const Metric& metric, const PlannerSettings& settings, double lambda,
                              const Feasibility& feasibility = {});

// The dynamic programme maximises Σ metric (or the worst point, per
// settings); mean − λ·std is not additive along the path, so each cell's
// plan is the planner's and the score is evaluated on it (docs/studies.md).
Placement best_placement(const Robot& robot, const Path& path, const std::vector<int>& configurations,
                         PsiReference ref, const Metric& metric, const PlannerSettings& settings, const Grid& grid,
                         double lambda, const std::function<void(int, int)>& progress = {},
                         const ParallelOptions& parallel = {}, const Feasibility& feasibility = {});

}  // namespace swivel
