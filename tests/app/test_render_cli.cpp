// swivel render from the command line: images of the asked size, one-line
// errors with exit code 2 for bad input, and never a partial PNG.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/scene/image.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/urdf_chain.hpp"

using namespace swivel;
namespace fs = std::filesystem;

namespace {

const std::string kQ = "--q 0,0.5,0,-1.2,0,0.8,0";

// A bad-input run: exit 2, exactly one line on stderr, nothing written.
void expect_input_error(const std::string& args, const std::string& expected_start, const test::TestDir& out) {
  const test::CliResult r = test::run_swivel("render " + args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind(expected_start, 0), 0u) << "got: " << r.err;
  EXPECT_EQ(out.count(), 0u) << args;
}

}  // namespace

TEST(RenderCli, WritesPngsOfTheAskedSizeWithBothBackends) {
  const test::TestDir out("swivel_render_cli");
  for (const char* backend : {"embree", "gl"}) {
    const std::string png = out.file(std::string(backend) + ".png");
    const test::CliResult r =
        test::run_swivel("render " + kQ + " --size 96x64 --spp 1 --backend " + backend + " --overlays all -o " + png);
    if (std::string(backend) == "gl" && r.code == 1 && r.err.find("OSMesa") != std::string::npos)
      GTEST_SKIP() << "OpenGL through OSMesa unavailable: " << r.err;
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + png + " (96x64, " + backend), std::string::npos) << r.out;
    const Image img = read_png(png);
    EXPECT_EQ(img.width, 96);
    EXPECT_EQ(img.height, 64);
  }
  // A pose, ψ and configuration instead of q; JSON summary.
  const std::string png = out.file("pose.png");
  const test::CliResult r = test::run_swivel("render --position 0.5,0,0.5 --rpy 3.14159,0,0 --psi 0.5 --gc 2 --backend embree "
                                             "--size 64x48 --spp 1 --json -o " + png);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"backend\":\"embree\""), std::string::npos) << r.out;
  EXPECT_EQ(read_png(png).width, 64);
}

TEST(RenderCli, StudyWritesANumberedSequence) {
  const test::TestDir out("swivel_render_cli");
  const test::CliResult r = test::run_swivel("render --study seed001 --frames 2 --backend embree --size 64x48 --spp 1 "
                                             "--overlays path,floor -o " + out.file("frame.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out.file("frame_0000.png")));
  EXPECT_TRUE(fs::exists(out.file("frame_0001.png")));
  EXPECT_EQ(out.count(), 2u);
}

// Seed 000's own profile placement has no plan: the render falls back to the
// best placement of its placement search and says so on stderr.
TEST(RenderCli, StudyWithoutAPlanAtItsPlacementFallsBackToTheBestPlacement) {
  const test::TestDir out("swivel_render_cli");
  const std::string png = out.file("wall.png");
  const test::CliResult r = test::run_swivel("render --study seed000 --backend embree --size 64x48 --spp 1 "
                                             "--overlays path-arcs,plan,path -o " + png);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("no feasible plan at the profile placement"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("drawing the best placement x = "), std::string::npos) << r.err;
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_EQ(read_png(png).width, 64);  // one image, named as asked
  EXPECT_EQ(out.count(), 1u);
}

TEST(RenderCli, StudyDrawsPathArcsAtAChosenPathPointWithBothBackends) {
  const test::TestDir out("swivel_render_cli");
  for (const char* backend : {"embree", "gl"}) {
    const std::string png = out.file(std::string(backend) + ".png");
    const test::CliResult r = test::run_swivel(std::string("render --study seed001 --path-point -1 --arc-circles 6 --backend ") +
                                               backend + " --size 80x60 --spp 1 --overlays path-arcs,arc-groups,plan,"
                                               "plan-optimum,plan-constant,path,floor -o " + png);
    if (std::string(backend) == "gl" && r.code == 1 && r.err.find("OSMesa") != std::string::npos)
      GTEST_SKIP() << "OpenGL through OSMesa unavailable: " << r.err;
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_EQ(read_png(png).height, 60);
  }
  // The circles stand while the arm follows the plan.
  const test::CliResult r = test::run_swivel("render --study seed001 --frames 2 --backend embree --size 64x48 --spp 1 "
                                             "--overlays path-arcs,plan -o " + out.file("f.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out.file("f_0001.png")));
}

TEST(RenderCli, BadInputIsOneLineExitTwoAndNoFile) {
  const test::TestDir out("swivel_render_cli");
  const std::string o = " -o " + out.file("a.png");
  expect_input_error(kQ + " --size 12x10" + o, "--size: '12x10' is not a size (allowed: WxH, 16..8192", out);
  expect_input_error(kQ + " --size 640" + o, "--size: '640' is not a size", out);
  expect_input_error(kQ + " --size 64x48x" + o, "--size: '64x48x' is not a size", out);
  expect_input_error(kQ + " --backend vulkan" + o, "--backend: unknown backend 'vulkan' (allowed: embree, gl)", out);
  expect_input_error(kQ + " --overlays elbow,fog" + o, "--overlays: unknown overlay 'fog'", out);
  expect_input_error(kQ + " --camera 10,95,0" + o, "--camera: elevation", out);
  expect_input_error(kQ + " --camera 10,20" + o, "--camera: expected 3 comma-separated numbers", out);
  expect_input_error("--q 0,0,0" + o, "--q: expected 7 comma-separated numbers", out);
  expect_input_error(o, "--q: missing", out);
  expect_input_error(kQ, "-o: missing", out);
  expect_input_error(kQ + " -o " + out.file("no/such/dir/a.png"), "-o: folder '", out);
  expect_input_error(kQ + " --frames 3" + o, "--frames: only with --study", out);
  expect_input_error(kQ + " --path-point 3" + o, "--path-point: only with --study", out);
  expect_input_error("--study seed001 --frames 3 --path-point 2" + o, "--path-point: not with --frames", out);
  expect_input_error("--study seed001 --path-point 31" + o, "--path-point: 31 out of range (allowed: 0..30", out);
  expect_input_error("--study seed001 --arc-circles 0" + o, "--arc-circles: 0 out of range (allowed: 1..1000)", out);
  expect_input_error(kQ + " --urdf " + out.file("missing.urdf") + o, "--urdf: cannot read '", out);
  // A URDF whose mesh is missing: FILE:LINE: filename: ...
  const fs::path urdf_dir = out.path.parent_path() / ("swivel_render_cli_urdf_" + std::to_string(::getpid()));
  fs::create_directories(urdf_dir);
  const std::string urdf = (urdf_dir / "arm.urdf").string();
  std::ofstream(urdf) << "<robot name=\"r\">\n  <link name=\"a\">\n    <visual><geometry>\n"
                         "      <mesh filename=\"package://arm/meshes/base.stl\"/>\n    </geometry></visual>\n  </link>\n</robot>\n";
  expect_input_error(kQ + " --urdf " + urdf + o, urdf + ":4: filename: mesh 'package://arm/meshes/base.stl' not found", out);
  std::ofstream(urdf) << "<robot name=\"r\">\n  <link name=\"a\"\n</robot>\n";
  expect_input_error(kQ + " --urdf " + urdf + o, urdf + ":", out);
  fs::remove_all(urdf_dir);
  // The iiwa 14's URDF on the iiwa 7's kinematics.
  const std::string iiwa14 = test::shared_urdf("iiwa14");
  if (!iiwa14.empty()) expect_input_error(kQ + " --urdf " + iiwa14 + o, iiwa14 + ":", out);
}

TEST(RenderCli, FailedWriteLeavesNoPartialFile) {
  const test::TestDir out("swivel_render_cli");
  // The target is a folder: refused before rendering.
  fs::create_directories(out.path / "d.png");
  const test::CliResult r = test::run_swivel("render " + kQ + " --backend embree --size 32x32 --spp 1 -o " + out.file("d.png"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_EQ(out.count(), 1u);  // the folder only: no temporary file left
}
