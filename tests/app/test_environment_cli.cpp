// `swivel render` and `swivel gui` with --environment (issue 15): a bad
// environment file is one line, exit 2 and nothing written; a render near
// a post draws the post and the elbow circle's collided ψ (magenta); the
// explorer under Xvfb shows the ψ bars by cause and the colliding pair.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/scene/image.hpp"
#include "tests/support/cli_run.hpp"

using namespace swivel;
namespace fs = std::filesystem;

namespace {

// A post beside the pose 0.45, 0.1, 0.6 (flange down): configuration 2's
// ψ ∈ [−92.0°, −53.6°] is within the joint limits but link 3 hits the post
// (`swivel arcs --deg --position 0.45,0.1,0.6 --rpy 180,0,0 --environment`).
const char* kPost =
    "floor_z_m: 0.0\n"
    "obstacles:\n"
    "  - {name: post, cylinder: {radius_m: 0.06, length_m: 1.4}, position_m: [0.15, 0.4, 0.7]}\n";
const std::string kPose = "--deg --position 0.45,0.1,0.6 --rpy 180,0,0 --gc 2 --psi -70";

bool magenta(const uint8_t* p) {  // render/scene/scene_builder.hpp environment_palette::collision, shaded
  const int r = p[0], g = p[1], b = p[2];
  return r > 120 && b > 90 && g * 10 < 6 * std::min(r, b) && std::abs(r - b) < 110;
}
int magenta_pixels(const Image& im, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += magenta(im.at(x, y));
  return n;
}

}  // namespace

TEST(EnvironmentCli, BadEnvironmentIsOneLineExitTwoAndNothingWritten) {
  const test::TestDir d("swivel_env_cli");
  const std::string bad = d.write("bad.yaml",
                                  "floor_z_m: 0\nobstacles:\n"
                                  "  - {name: wall, box: {size_m: [0.03, -1, 1]}, position_m: [0.6, 0, 0.5]}\n");
  const std::string q = "--q 0,0.5,0,-1.2,0,0.8,0";
  struct Case {
    std::string args, start;
  };
  const std::vector<Case> cases = {
      {"render " + q + " --environment " + d.file("none.yaml") + " -o " + d.file("a.png"),
       "--environment: cannot read '" + d.file("none.yaml") + "'"},
      {"render " + q + " --environment " + bad + " -o " + d.file("a.png"),
       bad + ":3: obstacles[0].box.size_m[1]: out of range, got -1 (allowed:"},
      {"render --study seed001 --overlays path-arcs --environment " + bad + " -o " + d.file("a.png"), bad + ":3:"},
      {"gui --environment " + bad + " --screenshot " + d.file("g.png"), bad + ":3: obstacles[0].box.size_m[1]"},
      {"gui --environment " + d.file("none.yaml") + " --screenshot " + d.file("g.png"), "--environment: cannot read '"},
  };
  for (const Case& c : cases) {
    const test::CliResult r = test::run_swivel(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(test::line_count(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind(c.start, 0), 0u) << c.args << "\ngot: " << r.err;
    EXPECT_EQ(d.count(".png"), 0u) << c.args;
  }
}

// The post and the blocked arc of configuration 2 seen from above the
// circle (both backends): magenta where the arm at ψ = −70° touches the
// post and on the circle; nothing magenta without --environment.
TEST(EnvironmentCli, RenderDrawsThePostAndTheCollidedArc) {
  const test::TestDir d("swivel_env_cli");
  const std::string env = d.write("post.yaml", kPost);
  for (const std::string backend : {"gl", "embree"}) {
    const std::string out = d.file(backend + ".png"), plain = d.file(backend + "_plain.png");
    const std::string args = "render " + kPose + " --camera -60,40,0 --size 320x200 --backend " + backend +
                             " --overlays elbow,arcs,floor,environment";
    const test::CliResult r = test::run_swivel(args + " --environment " + env + " -o " + out);
    if (backend == "gl" && r.code != 0 && r.err.find("OSMesa") != std::string::npos) continue;
    ASSERT_EQ(r.code, 0) << r.err;
    // The legend names the blocked arc and its pair; the arm touches the post.
    EXPECT_NE(r.err.find("magenta in collision; [-92.0, -53.6] deg link_3 - post"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("collides with post"), std::string::npos) << r.err;
    const Image im = read_png(out);
    EXPECT_GT(magenta_pixels(im, 0, 0, im.width, im.height), 400) << backend << ": the post in contact, the arc";
    ASSERT_EQ(test::run_swivel(args + " -o " + plain).code, 0);
    const Image p = read_png(plain);
    EXPECT_LT(magenta_pixels(p, 0, 0, p.width, p.height), 20) << backend;
  }
}

// The explorer with the post: the ψ bar of configuration 2 has its
// collided stretch in magenta (right column), the 3D view the post in
// contact, and the layout file lists the environment toggle; without
// --environment no magenta anywhere.
TEST(EnvironmentCli, GuiScreenshotShowsCollisionsByCause) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run not found (apt-get install xvfb xauth): the GUI test needs an X server";
  const test::TestDir d("swivel_env_cli");
  const std::string env = d.write("post.yaml", kPost);
  auto run = [&](const std::string& extra, const std::string& png) {
    return test::run_swivel_under_xvfb("gui " + kPose + " --camera -60,40 --size 1200x800 --frames 3 --screenshot " + png + extra,
                                       d.file("log.txt"));
  };
  const std::string layout = d.file("layout.txt");
  ASSERT_EQ(run(" --environment " + env + " --layout-file " + layout, d.file("env.png")), 0) << d.file("log.txt");
  ASSERT_EQ(run("", d.file("plain.png")), 0);
  const Image with = read_png(d.file("env.png")), without = read_png(d.file("plain.png"));
  const int column_x = with.width - 430;  // app/gui/gui_panels.hpp Layout::column_w
  EXPECT_GT(magenta_pixels(with, column_x, 0, with.width, with.height), 200) << "the psi bars' collided stretches";
  EXPECT_GT(magenta_pixels(with, 0, 230, column_x, with.height), 500) << "the post in contact in the 3D view";
  EXPECT_LT(magenta_pixels(without, 0, 0, without.width, without.height), 20);
  std::ifstream in(layout);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("environment"), std::string::npos) << text;
}
