// The explorer's window under Xvfb (Mesa llvmpipe): `swivel gui` starts,
// renders 5 frames, writes a screenshot and exits 0; the screenshot is
// compared loosely with tests/snapshots/gui/gui_default.png.
//
// Refresh the golden after an intended change of the GUI's look:
//   SWIVEL_UPDATE_SNAPSHOTS=1 build/swivel_tests --gtest_filter='GuiWindow*'
// and look at it before committing.
//
// Tolerance (loose on purpose: the window is ImGui text plus a llvmpipe
// render, and another CPU or Mesa build moves antialiased edges): the test
// fails when more than 2 % of the pixels differ by more than 48/255 in some
// channel, or the PSNR falls below 20 dB. A panel missing, the 3D view
// empty or the arm in another pose fails it; a glyph or an edge pixel does not.
#include <gtest/gtest.h>

#include <fstream>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "render/scene/image.hpp"
#include "tests/support/cli_run.hpp"
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using swivel::test::have_xvfb_run;

}  // namespace

TEST(GuiWindow, ScreenshotUnderXvfbMatchesTheGolden) {
  if (!have_xvfb_run()) GTEST_SKIP() << "xvfb-run not found (apt-get install xvfb xauth): the GUI test needs an X server";
  const fs::path dir = fs::temp_directory_path() / ("swivel_gui_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "out.png").string();
  const std::string cmd = std::string("xvfb-run -a -s \"-screen 0 1600x1000x24\" ") + SWIVEL_BINARY +
                          " gui --size 1024x640 --screenshot " + out + " --frames 5 > " + (dir / "log.txt").string() +
                          " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << cmd << "\n(see " << (dir / "log.txt").string() << ")";
  ASSERT_TRUE(fs::exists(out));
  const swivel::Image got = swivel::read_png(out);
  EXPECT_EQ(got.width, 1024);
  EXPECT_EQ(got.height, 640);
  const std::string golden = std::string(SWIVEL_SOURCE_DIR) + "/tests/snapshots/gui/gui_default.png";
  if (std::getenv("SWIVEL_UPDATE_SNAPSHOTS")) {
    fs::copy_file(out, golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden written: " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden;
  const swivel::Image want = swivel::read_png(golden);
  ASSERT_EQ(want.width, got.width);
  ASSERT_EQ(want.height, got.height);
  const swivel::ImageDiff d = swivel::compare_images(got, want, 48);
  EXPECT_LT(d.fraction_over, 0.02) << "PSNR " << d.psnr_db << " dB; actual image: " << out;
  EXPECT_GT(d.psnr_db, 20.0) << "actual image: " << out;
  if (!HasFailure()) fs::remove_all(dir);
}

// `swivel gui --study` starts with the target at the path's first point
// (of the placement playback follows) and the plan's first (gc, ψ) (issue 18).
TEST(GuiWindow, StudyStartsAtThePathsFirstPoint) {
  if (!have_xvfb_run()) GTEST_SKIP() << "xvfb-run not found (apt-get install xvfb xauth): the GUI test needs an X server";
  const fs::path dir = fs::temp_directory_path() / ("swivel_gui_start_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string layout = (dir / "layout.txt").string();
  const std::string cmd = std::string("xvfb-run -a -s \"-screen 0 1600x1000x24\" ") + SWIVEL_BINARY +
                          " gui --size 800x600 --study seed001 --screenshot " + (dir / "s.png").string() +
                          " --frames 2 --layout-file " + layout + " > " + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(layout);
  std::string line, state;
  while (std::getline(in, line))
    if (line.rfind("state ", 0) == 0) state = line;
  // seed001's path starts at (-0.25, -0.1, 0.8) (assets/studies/seed001_pose.yaml, profile at its own start).
  EXPECT_NE(state.find(" position=-0.2500,-0.1000,0.8000"), std::string::npos) << state;
  EXPECT_NE(state.find(" gc=3 "), std::string::npos) << state;  // the plan's first configuration
  fs::remove_all(dir);
}

// A user at click level (issue 7): under Xvfb, xdotool moves the pointer
// and presses the buttons of `swivel gui --study seed001`, the window's
// --layout-file says where its controls are and what the state became, F12
// takes the window's screenshot after each action. Orbit, pan, zoom, drag
// the ψ slider, pick configuration 3, toggle two overlays, Play, Export PNG,
// Write report; each must change the state (or write its file) as it says.
namespace {

const char* kClickScript = R"SH(#!/bin/bash
set -u
BIN=$1; OUT=$2
cd "$OUT"
L=$OUT/layout.txt
"$BIN" gui --size 1280x720 --study seed001 --layout-file "$L" --snapshot-prefix "$OUT/shot" > app.log 2>&1 &
APP=$!
trap 'kill $APP 2>/dev/null' EXIT
for i in $(seq 1 600); do [ -s "$L" ] && break; sleep 0.2; done
[ -s "$L" ] || { echo "no layout file"; exit 1; }
WIN=$(xdotool search --name "swivel explorer" | head -1)
rect() { awk -v n="$1" '$1==n {print $2, $3, $4, $5; exit}' "$L"; }
centre() { awk -v n="$1" '$1==n {printf "%d %d\n", ($2+$4)/2, ($3+$5)/2; exit}' "$L"; }
note() { echo "$1 $(grep '^state' "$L" | cut -d' ' -f2-)" >> "$OUT/steps.txt"; }
shots=0
shot() {
  sleep 0.6; shots=$((shots+1)); local f=$(printf "%s/shot_%03d.png" "$OUT" $shots)
  xdotool mousemove --window $WIN 1275 5 key --window $WIN F12
  for i in $(seq 1 150); do [ -s "$f" ] && break; sleep 0.1; done
  sleep 0.2; note "$1"
}
visible() {
  for k in $(seq 1 40); do
    read x0 y0 x1 y1 < <(rect "$1")
    if [ "${y1:-0}" -gt 712 ]; then xdotool mousemove --window $WIN 1275 400 click 5
    elif [ "${y0:-0}" -lt 30 ]; then xdotool mousemove --window $WIN 1275 400 click 4
    else return 0; fi
    sleep 0.4
  done
  return 1
}
click() { visible "$1"; read x y < <(centre "$1"); xdotool mousemove --window $WIN $x $y; sleep 0.3; xdotool click 1; }
drag() {  # button x0 y0 dx dy
  xdotool mousemove --window $WIN $2 $3 mousedown $1; sleep 0.3
  for k in 1 2 3 4 5 6; do xdotool mousemove --window $WIN $(($2 + $4 * k / 6)) $(($3 + $5 * k / 6)); sleep 0.15; done
  xdotool mouseup $1
}
sleep 1; shot start
read vx0 vy0 vx1 vy1 < <(rect view); cx=$(( (vx0 + vx1) / 2 )); cy=$(( (vy0 + vy1) / 2 ))
drag 1 $cx $cy 150 30; shot orbit
drag 3 $cx $cy -60 25; shot pan
xdotool mousemove --window $WIN $cx $cy; for k in 1 2 3; do xdotool click 4; sleep 0.2; done; shot zoom
visible psi_slider; read sx0 sy0 sx1 sy1 < <(rect psi_slider)
drag 1 $(( (sx0 + sx1) / 2 )) $(( (sy0 + sy1) / 2 )) $(( (sx1 - sx0) / 3 )) 0; shot psi
click gc3; shot gc3
click compliance; sleep 0.4; click axes; shot overlays
click play; sleep 2; shot play
click export_png; for i in $(seq 1 150); do grep -q "^status wrote .*png" "$L" && break; sleep 0.2; done; shot export
click write_report; for i in $(seq 1 600); do grep -q "^status wrote .*pdf\|^status Write report failed" "$L" && break; sleep 0.5; done
shot report
grep '^status' "$L" >> "$OUT/steps.txt"
)SH";

// The value of `key=` in a steps.txt line.
std::string field(const std::string& line, const std::string& key) {
  const size_t p = line.find(" " + key + "=");
  if (p == std::string::npos) return "";
  const size_t b = p + key.size() + 2, e = line.find(' ', b);
  return line.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

}  // namespace

TEST(GuiWindow, AUserClicksThroughEveryPanel) {
  if (!have_xvfb_run()) GTEST_SKIP() << "xvfb-run not found (apt-get install xvfb xauth)";
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "xdotool not found (tools/install-deps.sh installs it): the click-level GUI test needs it";
  const fs::path dir = fs::temp_directory_path() / ("swivel_gui_click_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir / "click.sh").c_str(), "w");
    ASSERT_TRUE(f);
    std::fputs(kClickScript, f);
    std::fclose(f);
  }
  const std::string cmd = std::string("xvfb-run -a -s \"-screen 0 1280x720x24\" bash ") + (dir / "click.sh").string() +
                          " " + SWIVEL_BINARY + " " + dir.string() + " > " + (dir / "driver.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n(see " << dir.string() << ")";
  std::map<std::string, std::string> step;
  std::string status;
  {
    std::FILE* f = std::fopen((dir / "steps.txt").c_str(), "r");
    ASSERT_TRUE(f) << "no steps.txt in " << dir;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, f)) {
      std::string line(buf);
      if (!line.empty() && line.back() == '\n') line.pop_back();
      if (line.rfind("status ", 0) == 0) status = line;
      else step[line.substr(0, line.find(' '))] = " " + line.substr(line.find(' ') + 1);
    }
    std::fclose(f);
  }
  for (const char* s : {"start", "orbit", "pan", "zoom", "psi", "gc3", "overlays", "play", "export", "report"})
    ASSERT_TRUE(step.count(s)) << "step " << s << " missing (see " << dir << ")";
  auto num = [&](const char* s, const char* k) { return std::stod(field(step[s], k)); };
  EXPECT_NE(num("orbit", "azimuth_deg"), num("start", "azimuth_deg"));    // left drag orbits
  EXPECT_NE(num("orbit", "elevation_deg"), num("start", "elevation_deg"));
  EXPECT_LT(std::abs(num("orbit", "azimuth_deg") - num("start", "azimuth_deg")), 120.0);  // by the drag, not a jump
  EXPECT_NE(field(step["pan"], "target"), field(step["orbit"], "target"));  // right drag pans
  EXPECT_EQ(num("pan", "azimuth_deg"), num("orbit", "azimuth_deg"));
  EXPECT_LT(num("zoom", "distance_m"), num("pan", "distance_m"));           // the wheel zooms in
  EXPECT_NE(num("psi", "psi_deg"), num("zoom", "psi_deg"));                 // the slider drags ψ
  EXPECT_EQ(field(step["gc3"], "gc"), "3");
  const std::string ov0 = field(step["gc3"], "overlays"), ov1 = field(step["overlays"], "overlays");
  ASSERT_EQ(ov0.size(), 7u);
  EXPECT_NE(ov0[3], ov1[3]);  // compliance
  EXPECT_NE(ov0[5], ov1[5]);  // axes
  EXPECT_EQ(field(step["play"], "follow_plan"), "1");
  EXPECT_GT(std::stoi(field(step["play"], "path_index")), 0);
  EXPECT_TRUE(fs::exists(dir / "swivel_view.png"));
  EXPECT_TRUE(fs::exists(dir / "swivel_report.pdf")) << status;
  for (int k = 1; k <= 10; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "shot_%03d.png", k);
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  // Two screenshots of different views differ in the 3D view.
  const swivel::Image a = swivel::read_png((dir / "shot_001.png").string()), b = swivel::read_png((dir / "shot_002.png").string());
  EXPECT_LT(swivel::compare_images(a, b, 48).psnr_db, 30.0);
  if (!HasFailure()) fs::remove_all(dir);
}
