// The report's sections, one source file each (reports/report_*.cpp), and
// the data they share. Internal to the report.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/redundancy/arcs.hpp"
#include "analysis/studies/shown_profile.hpp"
#include "analysis/studies/study_results.hpp"
#include "meshes/collision/study_environment.hpp"
#include "analysis/redundancy/sweep.hpp"
#include "render/scene/image.hpp"
#include "render/scene/scene_builder.hpp"
#include "reports/charts/heatmap.hpp"
#include "reports/charts/line_chart.hpp"
#include "reports/report/report.hpp"
#include "reports/report/report_document.hpp"

namespace swivel::report {

constexpr double kDeg = 180.0 / kPi;

struct StudyRun {
  Study study;
  StudyResults results;
  std::shared_ptr<const SceneCollision> cell;  // the study's cell (study.collision), null without one
  // The placement whose profile the report shows in full and renders:
  // shown_profile() (analysis/studies/shown_profile.hpp), the best placement
  // when there is one with a plan, else the study's own.
  const ProfileResults& shown() const { return shown_profile(results); }
  // The same as the seeds posed the study (joint limits only), for the
  // findings on their claims: the shown profile when the study has no cell.
  const ProfileResults& shown_as_posed() const {
    if (results.best_profile_as_posed && results.best_profile_as_posed->plan.found) return *results.best_profile_as_posed;
    if (results.profile_as_posed) return *results.profile_as_posed;
    return shown();
  }
};

// The report's view of the analysis of one flange pose against ψ (seed 001
// chs. 2–4): the pose at the middle of a study's path, in that study's ψ
// convention; the figures from analysis/metrics/sweep_figures.hpp.
struct PoseView {
  const Study* study = nullptr;
  int point = 0;  // path index of the pose
  Pose pose;
  SwivelForms forms;
  FeasibleArcs arcs;
  PsiSweep sweep;                      // swivel ψ
  std::array<IkSolution, 8> at_zero;   // at the study's ψ = 0
  std::vector<double> psi_study_deg;   // per sweep sample, the study's ψ in degrees
  // Per configuration and sample; NaN where q(ψ) is outside the limits.
  std::array<std::vector<double>, 8> c_g, c_m, c_tot;
  // Per elbow sign (0: q4 ≥ 0, 1: q4 < 0) and sample; NaN where singular.
  std::array<std::vector<double>, 2> k_xx, k_x, yoshikawa;
  std::array<double, 8> q4_deviation_rad{};  // max |q4(ψ) − q4(ψ₀)| over the sweep
  double priority = 0.5;
};

PoseView view_pose(const Study& study, int samples = 721);

enum class Verdict { Holds, DoesNotHold, Observation };
struct Finding {
  std::string source;  // "Seed 000 §5.2.3"
  std::string claim;
  Verdict verdict = Verdict::Observation;
  std::string numbers;
};

// Formatting shared by the findings and the tests: a true minus sign.
std::string fixed(double v, int decimals);
std::string deg(double rad, int decimals = 1);  // "−22.0°"
// A metric value in the report's unit: N/mm for k_xx and k_u, else as is.
double metric_display(const Metric& m, double v);
std::string metric_display_unit(const Metric& m);

// Series helpers for the sections.
charts::Series profile_series(const std::string& label, const std::vector<double>& x,
                              const std::vector<std::optional<double>>& y, int style);

// The clearance chart of a profile in a cell (issue 15): per path point
// the smallest distance (mm) of the plan's state to the cell, as the study
// computed it (PlanStep::clearance_m), beside the best constant ψ's; the
// closest pair named where it changes (up to kMaxPairLabels runs of one
// pair; the run holding the minimum is named there, with the value); the constraints' min_clearance_m drawn as a floor; y from 0.
// Nothing without a cell or a plan.
struct ClearanceFigure {
  charts::LineChart chart;
  std::string caption;
};
constexpr int kMaxPairLabels = 6;
std::optional<ClearanceFigure> clearance_figure(const Study& study, const ProfileResults& profile, const std::string& where);

void add_title_page(Document& doc, const std::vector<StudyRun>& runs, const PoseView& pose,
                    const ReportOptions& options);
void add_pose_section(Document& doc, const PoseView& pose);
void add_path_section(Document& doc, const StudyRun& run);

struct RenderedPair {
  const StudyRun* run = nullptr;
  Image start, end;
  std::string overlays;
  // The feasible swivel arcs along the path (seed 001 figs. 4.11, 4.19) at
  // the first and last point; `arc_points`: the path indices of the circles.
  Image arcs_start, arcs_end;
  std::vector<int> arc_points;
  CameraSpec arcs_camera;
  std::string model;  // "the built-in iiwa model" or "the meshes of URDF FILE"
  bool cell = false;  // drawn in the study's cell (collided ψ in their own colour)
};
// The study's cell in a caption: its description with the file's name
// only (study.collision set).
std::string cell_name(const Study& st);

std::vector<RenderedPair> render_plans(const std::vector<StudyRun>& runs, const ReportOptions& options);
void add_render_section(Document& doc, const std::vector<RenderedPair>& renders);

std::vector<Finding> compute_findings(const std::vector<StudyRun>& runs, const PoseView& pose);
void add_findings_section(Document& doc, const std::vector<Finding>& findings);

// The geometry draw_heatmap() gives its plot, to mark a cell on it.
struct MapFrame {
  Rect plot;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  double px(double x) const { return plot.x + (x - x_lo) / (x_hi - x_lo) * plot.w; }
  double py(double y) const { return plot.bottom() - (y - y_lo) / (y_hi - y_lo) * plot.h; }
};
MapFrame heatmap_frame(cairo_t* cr, const charts::Heatmap& map, const Rect& area);

}  // namespace swivel::report
