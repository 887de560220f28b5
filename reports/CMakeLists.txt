# Charts on Cairo (vector into PDF pages, raster into PNG) with DejaVu Sans
# through cairo-ft; the report of a study builds on them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-ft fontconfig)

add_library(swivel_reports
  color.cpp
  text.cpp
  scale.cpp
  fill.cpp
  legend.cpp
  axes.cpp
  line_chart.cpp
  map_grid.cpp
  heatmap.cpp
  category_map.cpp
  arc_bands.cpp
  small_multiples.cpp
  sweep_series.cpp
  output.cpp
  report.cpp
  report_document.cpp
  report_findings.cpp
  report_path.cpp
  report_pose.cpp
  report_renders.cpp
)
target_include_directories(swivel_reports PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swivel_reports PUBLIC swivel_analysis PkgConfig::CAIRO)
target_link_libraries(swivel_reports PUBLIC swivel_render)
