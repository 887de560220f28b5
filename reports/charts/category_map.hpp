// Categorical maps over an x–z grid with a legend: seed 000's maps of
// realisable paths (§5.2.3, figs. 18–25: feasible / outside the workspace /
// joint limits violated), and any other classification.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "reports/charts/fill.hpp"
#include "reports/charts/legend.hpp"
#include "reports/charts/map_grid.hpp"
#include "reports/charts/scale.hpp"

namespace swivel::charts {

struct Category {
  std::string label;
  Fill fill;
};

struct CategoryMap {
  std::string title;
  Axis x, y;  // ranges default to the grid's outer edges
  MapGrid grid;
  std::vector<int> cells;  // one category index per cell (MapGrid order)
  std::vector<Category> categories;
  bool equal_aspect = true;
  LegendPlace legend = LegendPlace::Right;
};

// Seed 000's three classes in its colours (yellow feasible, dark blue out
// of reach, light blue joint limits), in the order of analysis' Cell enum
// (0 feasible, 1 outside workspace, 2 joint limits). In grey they read as
// light, dark and mid grey, and the joint-limit class is also hatched.
std::vector<Category> feasibility_categories();
// The same three, then issue 15's two (analysis' Cell 3 and 4): collision
// (red, cross-hatched) and constraint (orange, dotted).
std::vector<Category> cell_categories();

// The i-th category of a longer classification: lightness steps of 11 L*
// from light to dark, every other one hatched (cycles after 8).
Fill category_fill(int i);

// Throws std::invalid_argument for a bad grid, a wrong number of cells or
// a cell naming no category.
void validate(const CategoryMap& map);

void draw_category_map(cairo_t* cr, const CategoryMap& map, const Rect& area);

}  // namespace swivel::charts
