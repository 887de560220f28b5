// Line charts: several series against one x axis, broken where a series
// must not be joined, with shaded x ranges and reference lines (seed 001
// fig. 2.22: q(ψ) of a configuration, infeasible ψ shaded, the current ψ
// marked).
#pragma once

#include <cairo.h>

#include <string>
#include <utility>
#include <vector>

#include "reports/charts/axes.hpp"
#include "reports/charts/fill.hpp"
#include "reports/charts/legend.hpp"
#include "reports/charts/scale.hpp"

namespace swivel::charts {

struct Series {
  std::string label;
  std::vector<double> x, y;  // finite values only; breaks are explicit
  // Empty, or one flag per point: true at k when points k−1 and k must not
  // be joined (a branch change: ConfigurationSweep::branch_break).
  std::vector<bool> break_before;
  int style = -1;  // index into series_style(); −1: the series' position
};

// x ranges shaded across the whole plot height, e.g. infeasible ψ.
struct ShadedRanges {
  std::string label;  // legend entry; none when empty
  std::vector<std::pair<double, double>> ranges;
  Fill fill{ink::shade};
};

// A vertical (at x) or horizontal (at y) line across the plot, e.g. the
// current ψ or a joint limit. It is part of the data: the axis range
// includes it.
struct ReferenceLine {
  enum class Along { X, Y };
  Along along = Along::X;
  double at = 0;
  std::string label;  // legend entry; none when empty
  LineStyle style{ink::marker, {}, 1.1};
};

// A data point marked with a dot and named by a short text beside it (e.g.
// where the closest pair of a clearance changes). Part of the data: the
// axis range includes it; the text stays inside the plot.
struct PointLabel {
  double x = 0, y = 0;
  std::string text;
};

struct LineChart {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  std::vector<ShadedRanges> shaded;
  std::vector<ReferenceLine> lines;
  std::vector<PointLabel> labels;
  LegendPlace legend = LegendPlace::Right;
};

// Throws std::invalid_argument (naming the chart and series) for a
// non-finite value (of a series, a range, a line or a label), x and y of
// different lengths, or a break_before of the wrong length.
void validate(const LineChart& chart);

// Series, then shaded ranges, then reference lines that have labels.
std::vector<LegendEntry> legend_entries(const LineChart& chart);

// Draws the chart into area (points in cr's user space).
void draw_line_chart(cairo_t* cr, const LineChart& chart, const Rect& area);

}  // namespace swivel::charts
