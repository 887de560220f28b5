#include "analysis/studies/placement.hpp"

#include "analysis/core/parallel.hpp"

namespace swivel {

PlacementCell score_placement(const Robot& robot, const Path& placed, const std::vector<int>& configurations,
                              PsiReference ref, const Metric& metric, const PlannerSettings& settings, double lambda,
                              const Feasibility& feasibility) {
  PlacementCell c;
  const PathAnalysis a = analyze_path(robot, placed, configurations, ref, metric, feasibility);
  if (!a.reachable()) return c;
  const Plan plan = plan_path(robot, placed, a, metric, settings);
  if (!plan.found) return c;
  c.planned = true;
  c.mean = plan.mean;
  c.stddev = plan.stddev;
  c.worst = plan.worst;
  c.score = plan.mean - lambda * plan.stddev;
  c.gc = plan.steps.front().gc;
  return c;
}

Placement best_placement(const Robot& robot, const Path& path, const std::vector<int>& configurations,
                         PsiReference ref, const Metric& metric, const PlannerSettings& settings, const Grid& grid,
                         double lambda, const std::function<void(int, int)>& progress,
                         const ParallelOptions& parallel, const Feasibility& feasibility) {
  Placement out;
  out.grid = grid;
  out.lambda = lambda;
  out.cells.assign(grid.cells(), {});
  parallel_for(
      grid.cells(),
      [&](int cell) {
        const Path placed = placed_at(path, grid.x(cell % grid.nx), grid.z(cell / grid.nx));
        const Feasibility f =
            feasibility.active() ? feasibility.placed(path_motion(path, placed)) : feasibility;
        out.cells[cell] = score_placement(robot, placed, configurations, ref, metric, settings, lambda, f);
      },
      progress, parallel);
  for (int c = 0; c < grid.cells(); ++c)
    if (out.cells[c].planned && (out.best < 0 || out.cells[c].score > out.cells[out.best].score)) out.best = c;
  return out;
}

}  // namespace swivel
