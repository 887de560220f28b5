#include "reports/charts/category_map.hpp"

#include <array>
#include <stdexcept>

#include "reports/charts/axes.hpp"
#include "reports/charts/style.hpp"

namespace swivel::charts {

std::vector<Category> feasibility_categories() {
  return {
      {"feasible", {hex(0xf3dc5c), Hatch::None, {}, 4.0}},                          // L* 87
      {"outside workspace", {hex(0x1f3a6e), Hatch::None, {}, 4.0}},                 // L* 25
      {"joint limits violated", {hex(0x7fb2e5), Hatch::Diagonal, hex(0x2f5f9a), 3.5}},  // L* 71, hatched
  };
}

std::vector<Category> cell_categories() {
  std::vector<Category> c = feasibility_categories();
  c.push_back({"collision", {hex(0xd9534f), Hatch::Cross, hex(0x7a1f1c), 4.0}});                // L* 53
  c.push_back({"below the constraints", {hex(0xf0a04b), Hatch::Dots, hex(0x8a4b0f), 4.0}});    // L* 73
  return c;
}

Fill category_fill(int i) {
  // L* ≈ 95, 84, 74, 63, 52, 41, 29, 18: steps of about 11, tinted green.
  static const std::array<std::uint32_t, 8> colors = {0xe5f5e0, 0xb6dcc0, 0x8cc2a3, 0x66a58a,
                                                      0x468870, 0x2c6a59, 0x184d42, 0x08312b};
  const size_t k = size_t(((i % 8) + 8) % 8);
  Fill f{hex(colors[k]), k % 2 ? Hatch::BackDiagonal : Hatch::None, {}, 3.5};
  f.ink = k < 4 ? hex(0x184d42) : hex(0xe5f5e0);  // hatch dark on light, light on dark
  return f;
}

void validate(const CategoryMap& m) {
  validate(m.grid, m.title);
  const auto fail = [&](const std::string& what) { throw std::invalid_argument("category map \"" + m.title + "\": " + what); };
  if (m.cells.size() != m.grid.cells()) fail("needs one category per cell");
  for (size_t c = 0; c < m.cells.size(); ++c)
    if (m.cells[c] < 0 || m.cells[c] >= int(m.categories.size()))
      fail("cell " + std::to_string(c) + " names category " + std::to_string(m.cells[c]) + ", which does not exist");
}

void draw_category_map(cairo_t* cr, const CategoryMap& m, const Rect& area) {
  validate(m);
  const MapGrid& g = m.grid;
  std::vector<LegendEntry> legend;
  for (const auto& c : m.categories) legend.push_back(LegendEntry::of_fill(c.label, c.fill));

  const std::string xt = axis_title(m.x), yt = axis_title(m.y);
  const double xlo = m.x.min.value_or(g.x_lo()), xhi = m.x.max.value_or(g.x_hi());
  const double ylo = m.y.min.value_or(g.y_lo()), yhi = m.y.max.value_or(g.y_hi());
  Scale sy = fixed_scale(ylo, yhi, m.y.ticks, area.h * 0.7, style::y_tick_spacing);
  Margins mg;
  mg.left = y_axis_width(cr, sy, !yt.empty());
  mg.bottom = x_axis_height(!xt.empty());
  mg.top = 4;
  mg.right = m.legend == LegendPlace::Right ? 0 : 12;
  ChartLayout L = layout_chart(cr, area, m.title, mg, legend, m.legend);
  Rect p = m.equal_aspect ? equal_aspect(L.plot, xhi - xlo, yhi - ylo) : L.plot;
  // Equal aspect leaves room beside the map: the legend follows the map,
  // and the two are centred together.
  const double spare = L.plot.w - p.w;
  if (m.legend == LegendPlace::Right) L.legend.x -= spare;
  p.x += 0.5 * spare;
  L.legend.x += 0.5 * spare;
  const Scale sx = fixed_scale(xlo, xhi, m.x.ticks, p.w, style::x_tick_spacing);
  sy = fixed_scale(ylo, yhi, m.y.ticks, p.h, style::y_tick_spacing);

  cairo_save(cr);
  paint_cells(cr, g, sx, sy, p, [&](size_t c) { return m.categories[size_t(m.cells[c])].fill.color; });
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  cairo_clip(cr);
  for (size_t k = 0; k < m.categories.size(); ++k) {
    if (m.categories[k].fill.hatch == Hatch::None) continue;
    cairo_new_path(cr);
    add_cell_path(cr, g, sx, sy, p, [&](size_t c) { return m.cells[c] == int(k); });
    hatch_current_path(cr, m.categories[k].fill, p);
  }
  cairo_restore(cr);
  draw_border(cr, p);
  draw_x_axis(cr, p, sx, xt);
  draw_y_axis(cr, p, sy, yt);
  draw_title(cr, L, m.title);
  draw_legend(cr, legend, m.legend, L.legend);
}

}  // namespace swivel::charts
