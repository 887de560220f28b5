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

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.hpp"
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

bool have_xvfb_run() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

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
