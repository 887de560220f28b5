// The charting library's pieces: nice ticks and honest ranges, tick
// labels, palettes that survive a grey print, layout, input validation and
// atomic files. The pictures themselves: test_charts_snapshots.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

#include <unistd.h>

#include "reports/charts/arc_bands.hpp"
#include "reports/charts/category_map.hpp"
#include "reports/charts/heatmap.hpp"
#include "reports/charts/line_chart.hpp"
#include "reports/charts/output.hpp"
#include "reports/charts/scale.hpp"
#include "reports/charts/small_multiples.hpp"
#include "reports/charts/text.hpp"

using namespace swivel;
using namespace swivel::charts;
namespace fs = std::filesystem;

TEST(ChartScale, NiceStepsAreOneTwoFiveOrDegreeMultiples) {
  EXPECT_DOUBLE_EQ(nice_step(0.7, Ticks::Decimal), 1.0);
  EXPECT_DOUBLE_EQ(nice_step(1.3, Ticks::Decimal), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(2.2, Ticks::Decimal), 2.5);
  EXPECT_DOUBLE_EQ(nice_step(3.0, Ticks::Decimal), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(0.031, Ticks::Decimal), 0.05);
  EXPECT_DOUBLE_EQ(nice_step(6000, Ticks::Decimal), 10000);
  EXPECT_DOUBLE_EQ(nice_step(40, Ticks::Degrees), 45);
  EXPECT_DOUBLE_EQ(nice_step(50, Ticks::Degrees), 90);
  EXPECT_DOUBLE_EQ(nice_step(12, Ticks::Degrees), 15);
  EXPECT_DOUBLE_EQ(nice_step(3, Ticks::Degrees), 5);
}

TEST(ChartScale, TicksAreExactMultiplesWithoutDrift) {
  const auto t = ticks_between(-0.3, 0.31, 0.1);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_DOUBLE_EQ(t.front(), -0.30000000000000004);  // −3 × 0.1, not a running sum
  EXPECT_EQ(t[3], 0.0);
  EXPECT_FALSE(std::signbit(t[3]));  // no −0
  EXPECT_EQ(decimals_for(0.1), 1);
  EXPECT_EQ(decimals_for(2.5), 1);
  EXPECT_EQ(decimals_for(0.25), 2);
  EXPECT_EQ(decimals_for(50), 0);
}

TEST(ChartScale, FreeRangesHoldEveryDatumWithAir) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3), len(50, 600);
  for (int trial = 0; trial < 500; ++trial) {
    double a = u(rng), b = a + std::abs(u(rng)) * std::pow(10.0, -double(trial % 6));
    const Scale s = make_scale(Axis("v", "m"), a, b, len(rng), 30);
    ASSERT_LT(s.lo, a);
    ASSERT_GT(s.hi, b);
    // Air is modest: the data fill most of the axis.
    EXPECT_GE((b - a) / (s.hi - s.lo), 0.9);
    ASSERT_GE(s.ticks.size(), 2u) << a << " .. " << b;
    for (double t : s.ticks) {
      EXPECT_GE(t, s.lo);
      EXPECT_LE(t, s.hi);
    }
  }
}

TEST(ChartScale, FixedEndsAreKeptAndTicksSpacedForTheLength) {
  const Scale psi = make_scale(Axis("ψ", "°", -180, 180, Ticks::Degrees), -170, 170, 400, 42);
  EXPECT_EQ(psi.lo, -180);
  EXPECT_EQ(psi.hi, 180);
  EXPECT_EQ(psi.ticks, (std::vector<double>{-180, -135, -90, -45, 0, 45, 90, 135, 180}));
  const Scale narrow = make_scale(Axis("ψ", "°", -180, 180, Ticks::Degrees), -170, 170, 200, 42);
  EXPECT_EQ(narrow.ticks, (std::vector<double>{-180, -90, 0, 90, 180}));
  // One fixed end: the other from the data.
  Axis half("k", "N/mm");
  half.min = 0;
  const Scale k = make_scale(half, 3, 7, 300, 30);
  EXPECT_EQ(k.lo, 0);
  EXPECT_GT(k.hi, 7);
  // A constant series still gets a window around it; no data gives [0, 1].
  const Scale c = make_scale(Axis("q", "°"), 42, 42, 300, 30);
  EXPECT_LT(c.lo, 42);
  EXPECT_GT(c.hi, 42);
  EXPECT_GT(make_scale(Axis(), 1, 0, 300, 30).hi, make_scale(Axis(), 1, 0, 300, 30).lo);
}

TEST(ChartText, NumbersUseTrueMinusAndNoNegativeZero) {
  EXPECT_EQ(format_number(-180, 0), "\u2212" "180");
  EXPECT_EQ(format_number(-0.0001, 2), "0.00");
  EXPECT_EQ(format_number(2.5, 1), "2.5");
  EXPECT_EQ(axis_title(Axis("ψ", "°")), "ψ (°)");
  EXPECT_EQ(axis_title(Axis("c_TOT", "")), "c_TOT");
}

TEST(ChartText, DejaVuSansIsLoadedAndMeasures) {
  ASSERT_NE(dejavu_sans(Weight::Regular), nullptr);
  ASSERT_NE(dejavu_sans(Weight::Bold), dejavu_sans(Weight::Regular));
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
  cairo_t* cr = cairo_create(s);
  const double w = text_width(cr, "ψ (°)", {10, Weight::Regular});
  EXPECT_GT(w, 15);
  EXPECT_LT(w, 40);
  EXPECT_GT(text_width(cr, "ψ (°)", {10, Weight::Bold}), w);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
}

TEST(ChartColor, SeriesDifferInLightnessOrDash) {
  // Two series a grey print cannot tell apart would share lightness (within
  // 10 L*) and dash pattern; adjacent series differ by 10 L* in any case.
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      const LineStyle a = series_style(i), b = series_style(j);
      const bool by_lightness = std::abs(lightness(a.color) - lightness(b.color)) >= 10;
      EXPECT_TRUE(by_lightness || a.dash != b.dash) << i << " vs " << j;
      if (j == i + 1) {
        EXPECT_TRUE(by_lightness) << i << " vs " << j;
      }
    }
    EXPECT_LT(lightness(series_style(i).color), 75) << "series " << i << " too pale on white";
  }
}

TEST(ChartColor, ViridisRisesInLightness) {
  double prev = -1;
  for (int k = 0; k <= 100; ++k) {
    const double l = lightness(viridis(k / 100.0));
    EXPECT_GT(l, prev) << k;
    prev = l;
  }
  EXPECT_LT(lightness(viridis(0)), 20);
  EXPECT_GT(lightness(viridis(1)), 88);
}

TEST(ChartColor, CategoriesDifferInLightnessOrHatch) {
  const auto check = [](const std::vector<Fill>& f) {
    for (size_t i = 0; i < f.size(); ++i)
      for (size_t j = i + 1; j < f.size(); ++j)
        EXPECT_TRUE(std::abs(lightness(f[i].color) - lightness(f[j].color)) >= 12 || f[i].hatch != f[j].hatch)
            << i << " vs " << j;
  };
  std::vector<Fill> seed;
  for (const auto& c : feasibility_categories()) seed.push_back(c.fill);
  ASSERT_EQ(seed.size(), 3u);
  check(seed);
  std::vector<Fill> many;
  for (int i = 0; i < 8; ++i) many.push_back(category_fill(i));
  check(many);
}

TEST(ChartLayout, GridCellsTileTheAreaRowByRow) {
  const auto c = grid_cells({10, 20, 430, 210}, 8, 4, 10);
  ASSERT_EQ(c.size(), 8u);
  EXPECT_DOUBLE_EQ(c[0].x, 10);
  EXPECT_DOUBLE_EQ(c[0].y, 20);
  EXPECT_DOUBLE_EQ(c[0].w, 100);
  EXPECT_DOUBLE_EQ(c[0].h, 100);
  EXPECT_DOUBLE_EQ(c[3].right(), 440);
  EXPECT_DOUBLE_EQ(c[4].y, 130);
  EXPECT_DOUBLE_EQ(c[7].bottom(), 230);
  EXPECT_EQ(grid_cells({0, 0, 100, 100}, 5).size(), 5u);  // 3 columns: ceil(√5)
  EXPECT_DOUBLE_EQ(grid_cells({0, 0, 100, 100}, 5, 0, 5)[2].x, 70);
  EXPECT_TRUE(grid_cells({0, 0, 100, 100}, 0).empty());
}

TEST(ChartLayout, MapsKeepEqualAspect) {
  const Rect r = equal_aspect({0, 0, 300, 300}, 1.0, 1.5);
  EXPECT_DOUBLE_EQ(r.h, 300);
  EXPECT_DOUBLE_EQ(r.w, 200);
}

TEST(ChartValidation, RejectsNanAndMismatchedInput) {
  LineChart c;
  c.title = "t";
  c.series.push_back({"q1", {0, 1, 2}, {0, std::nan(""), 2}, {}, -1});
  EXPECT_THROW(validate(c), std::invalid_argument);
  c.series[0].y = {0, 1};
  EXPECT_THROW(validate(c), std::invalid_argument);
  c.series[0].y = {0, 1, 2};
  c.series[0].break_before = {false, true};
  EXPECT_THROW(validate(c), std::invalid_argument);
  c.series[0].break_before = {false, true, false};
  EXPECT_NO_THROW(validate(c));
  c.labels.push_back({1, std::nan(""), "min"});
  EXPECT_THROW(validate(c), std::invalid_argument);
  c.labels[0].y = 1;
  EXPECT_NO_THROW(validate(c));

  Heatmap h;
  h.grid = {0, 1, 0, 1, 2, 2};
  h.value = {1, 2, 3};
  EXPECT_THROW(validate(h), std::invalid_argument);
  h.value = {1, 2, 3, std::nan("")};
  EXPECT_THROW(validate(h), std::invalid_argument);
  h.has_value = {true, true, true, false};  // a NaN where there is no value is ignored
  EXPECT_NO_THROW(validate(h));
  h.grid.x_last = 0;
  EXPECT_THROW(validate(h), std::invalid_argument);

  CategoryMap m;
  m.grid = {0, 1, 0, 1, 2, 1};
  m.categories = feasibility_categories();
  m.cells = {0, 3};
  EXPECT_THROW(validate(m), std::invalid_argument);

  ArcBandChart a;
  a.rows.push_back({"q1", {{0.5, 0.2}}, false, false});
  EXPECT_THROW(validate(a), std::invalid_argument);
  a.rows[0].feasible = {{0.5, 1.0}, {0.2, 0.3}};  // unsorted
  EXPECT_THROW(validate(a), std::invalid_argument);
  const double pi = std::acos(-1.0);  // the charts take plain radians (no analysis types)
  a.rows[0].feasible = {{-pi, -3.0}, {0.2, pi}};
  EXPECT_NO_THROW(validate(a));
}

TEST(ChartOutput, FilesAppearWholeOrNotAtAll) {
  const fs::path dir = fs::temp_directory_path() / ("swivel_charts_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto blank = [](cairo_t* cr, const Rect& a) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, a.x + 2, a.y + 2, 4, 4);
    cairo_fill(cr);
  };
  write_png((dir / "a.png").string(), 20, 10, 2.0, blank);
  write_pdf((dir / "a.pdf").string(), 20, 10, blank);
  EXPECT_GT(fs::file_size(dir / "a.png"), 0u);
  EXPECT_GT(fs::file_size(dir / "a.pdf"), 0u);
  const Pixels p = rasterize(20, 10, 2.0, blank);
  EXPECT_EQ(p.width, 40);
  EXPECT_EQ(p.height, 20);
  EXPECT_EQ(p.rgb[0], 255);                          // white paper
  EXPECT_EQ(p.rgb[(size_t(6) * 40 + 6) * 3], 0);     // the black square
  // A draw that throws leaves no file, not even a temporary one.
  const auto bad = [](cairo_t*, const Rect&) { throw std::invalid_argument("bad data"); };
  EXPECT_THROW(write_png((dir / "b.png").string(), 20, 10, 1.0, bad), std::invalid_argument);
  EXPECT_THROW(write_pdf((dir / "b.pdf").string(), 20, 10, bad), std::invalid_argument);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2u);
  // An unwritable place is an error naming the path.
  try {
    write_png("/nonexistent-dir/x.png", 20, 10, 1.0, blank);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
