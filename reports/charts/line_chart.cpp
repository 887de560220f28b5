#include "reports/charts/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reports/charts/style.hpp"

namespace swivel::charts {

namespace {

LineStyle style_of(const LineChart& c, size_t i) {
  const int k = c.series[i].style >= 0 ? c.series[i].style : int(i);
  return series_style(k);
}

struct Extent {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

void draw_series(cairo_t* cr, const Series& s, const LineStyle& st, const Scale& sx, const Scale& sy,
                 const Rect& plot) {
  const size_t n = s.x.size();
  const auto px = [&](size_t k) { return sx.map(s.x[k], plot.x, plot.right()); };
  const auto py = [&](size_t k) { return sy.map(s.y[k], plot.bottom(), plot.y); };
  const auto breaks = [&](size_t k) { return !s.break_before.empty() && s.break_before[k]; };
  cairo_save(cr);
  apply(cr, st);
  size_t start = 0;
  for (size_t k = 0; k <= n; ++k) {
    if (k < n && k > start && !breaks(k)) continue;
    // [start, k) is one unbroken run.
    if (k == start + 1) {  // a lone point: a dot, so that no datum vanishes
      cairo_new_sub_path(cr);
      cairo_arc(cr, px(start), py(start), 0.9 * st.width_pt, 0, 6.28318530717958648);
      cairo_fill(cr);
    } else if (k > start + 1) {
      cairo_move_to(cr, px(start), py(start));
      for (size_t j = start + 1; j < k; ++j) cairo_line_to(cr, px(j), py(j));
      cairo_stroke(cr);
    }
    start = k;
  }
  cairo_restore(cr);
}

// The dot at the point and its text above and to the right, on a white
// ground; to the left where it would leave the plot on the right, below
// where it would leave it at the top.
void draw_point_label(cairo_t* cr, const PointLabel& l, const Scale& sx, const Scale& sy, const Rect& plot) {
  const double x = sx.map(l.x, plot.x, plot.right()), y = sy.map(l.y, plot.bottom(), plot.y);
  const Font& f = style::note;
  const double gap = 3.5, pad = 1.2, w = text_width(cr, l.text, f), h = 1.25 * f.size_pt;
  const bool left = x + gap + w + pad > plot.right(), below = y - gap - h - pad < plot.y;
  const double tx = left ? x - gap : x + gap, ty = below ? y + gap : y - gap;
  cairo_save(cr);
  set_source(cr, ink::text);
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, 2.0, 0, 6.28318530717958648);
  cairo_fill(cr);
  set_source(cr, Rgb{1, 1, 1}, 0.85);
  cairo_rectangle(cr, (left ? tx - w : tx) - pad, (below ? ty : ty - h) - pad, w + 2 * pad, h + 2 * pad);
  cairo_fill(cr);
  set_source(cr, ink::text);
  draw_text(cr, l.text, tx, ty, f, left ? HAlign::Right : HAlign::Left, below ? VAlign::Top : VAlign::Bottom);
  cairo_restore(cr);
}

}  // namespace

void validate(const LineChart& chart) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("line chart \"" + chart.title + "\": " + what);
  };
  for (const auto& s : chart.series) {
    if (s.x.size() != s.y.size()) fail("series \"" + s.label + "\": x and y differ in length");
    if (!s.break_before.empty() && s.break_before.size() != s.x.size())
      fail("series \"" + s.label + "\": break_before must be empty or one flag per point");
    for (size_t k = 0; k < s.x.size(); ++k)
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k]))
        fail("series \"" + s.label + "\": point " + std::to_string(k) +
             " is not finite (mark gaps with break_before, not NaN)");
  }
  for (const auto& r : chart.shaded)
    for (const auto& [a, b] : r.ranges)
      if (!std::isfinite(a) || !std::isfinite(b)) fail("shaded range \"" + r.label + "\" is not finite");
  for (const auto& l : chart.lines)
    if (!std::isfinite(l.at)) fail("reference line \"" + l.label + "\" is not finite");
  for (const auto& l : chart.labels)
    if (!std::isfinite(l.x) || !std::isfinite(l.y)) fail("point label \"" + l.text + "\" is not finite");
}

std::vector<LegendEntry> legend_entries(const LineChart& chart) {
  std::vector<LegendEntry> e;
  for (size_t i = 0; i < chart.series.size(); ++i)
    if (!chart.series[i].label.empty()) e.push_back(LegendEntry::of_line(chart.series[i].label, style_of(chart, i)));
  for (const auto& r : chart.shaded)
    if (!r.label.empty()) e.push_back(LegendEntry::of_fill(r.label, r.fill));
  for (const auto& l : chart.lines)
    if (!l.label.empty()) e.push_back(LegendEntry::of_line(l.label, l.style));
  return e;
}

void draw_line_chart(cairo_t* cr, const LineChart& chart, const Rect& area) {
  validate(chart);
  Extent ex, ey;
  for (const auto& s : chart.series)
    for (size_t k = 0; k < s.x.size(); ++k) {
      ex.add(s.x[k]);
      ey.add(s.y[k]);
    }
  for (const auto& l : chart.lines) (l.along == ReferenceLine::Along::X ? ex : ey).add(l.at);
  for (const auto& l : chart.labels) ex.add(l.x), ey.add(l.y);

  const auto legend = legend_entries(chart);
  const std::string xt = axis_title(chart.x), yt = axis_title(chart.y);
  // The y labels' width depends on the ticks, which depend on the plot's
  // height: size with a first guess of the height, then lay out for real.
  const double guess_h = area.h - x_axis_height(true) - (chart.title.empty() ? 0 : 16);
  Scale sy = make_scale(chart.y, ey.lo, ey.hi, guess_h, style::y_tick_spacing);
  Margins m;
  m.left = y_axis_width(cr, sy, !yt.empty());
  m.bottom = x_axis_height(!xt.empty());
  m.top = 4;
  m.right = chart.legend == LegendPlace::Right && !legend.empty() ? 0 : 12;  // room for the last x label
  const ChartLayout L = layout_chart(cr, area, chart.title, m, legend, chart.legend);
  const Rect& p = L.plot;
  const Scale sx = make_scale(chart.x, ex.lo, ex.hi, p.w, style::x_tick_spacing);
  sy = make_scale(chart.y, ey.lo, ey.hi, p.h, style::y_tick_spacing);

  cairo_save(cr);
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  cairo_clip(cr);
  for (const auto& r : chart.shaded)
    for (const auto& [a, b] : r.ranges) {
      const double x0 = sx.map(std::min(a, b), p.x, p.right()), x1 = sx.map(std::max(a, b), p.x, p.right());
      fill_rect(cr, r.fill, {x0, p.y, x1 - x0, p.h});
    }
  draw_grid(cr, p, &sx, &sy);
  for (const auto& l : chart.lines) {
    cairo_save(cr);
    apply(cr, l.style);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    if (l.along == ReferenceLine::Along::X) {
      const double x = sx.map(l.at, p.x, p.right());
      cairo_move_to(cr, x, p.y);
      cairo_line_to(cr, x, p.bottom());
    } else {
      const double y = sy.map(l.at, p.bottom(), p.y);
      cairo_move_to(cr, p.x, y);
      cairo_line_to(cr, p.right(), y);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
  }
  for (size_t i = 0; i < chart.series.size(); ++i) draw_series(cr, chart.series[i], style_of(chart, i), sx, sy, p);
  for (const auto& l : chart.labels) draw_point_label(cr, l, sx, sy, p);
  cairo_restore(cr);

  draw_border(cr, p);
  draw_x_axis(cr, p, sx, xt);
  draw_y_axis(cr, p, sy, yt);
  draw_title(cr, L, chart.title);
  draw_legend(cr, legend, chart.legend, L.legend);
}

}  // namespace swivel::charts
