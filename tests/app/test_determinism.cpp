// The same input gives the same bytes, whatever the thread count: swivel
// study (every CSV, and summary.json but for its wall times), sweep, arcs --json at SWIVEL_THREADS = 1, 2, 4; PNGs
// of the GL backend (OSMesa/llvmpipe) at LP_NUM_THREADS = 1, 2, and of
// Embree from run to run. Already elsewhere, not repeated here:
// FeasibilityMap.ResultsDoNotDependOnTheThreadCount (test_study.cpp),
// StudyCli.SameBytesWhateverTheThreadCount (default vs 1, test_study_cli.cpp),
// Embree.SameImageWhateverTheThreadCount (1, 2, 3, 8 threads, test_render.cpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/cli_run.hpp"
#include "tests/support/study_fixture.hpp"

namespace fs = std::filesystem;
using swivel::test::run_swivel;
using swivel::test::slurp;

namespace {

// A small study with every parallel stage (maps, placement).
const std::string kStudy = swivel::test::small_study_yaml({"det", "  kind: c_tot\n", "[0.3, 0.7, 5]", "[0.2, 0.8, 4]",
                                                        "placement:\n  x_m: [0.45, 0.55, 3]\n  z_m: [0.55, 0.65, 3]\n"
                                                        "  resolution_deg: 4\n"});

// Runs swivel with one environment variable set (unset again after).
swivel::test::CliResult run_with(const char* var, const std::string& value, const std::string& args) {
  setenv(var, value.c_str(), 1);
  auto r = run_swivel(args);
  unsetenv(var);
  return r;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(Determinism, StudyFilesAreTheSameBytesAt1_2_4Threads) {
  const swivel::test::TestDir tmp("swivel_determinism");
  const std::string study = tmp.file("det.yaml");
  std::ofstream(study) << kStudy;
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> contents;
  for (const char* threads : {"1", "2", "4"}) {
    const std::string out = tmp.file(std::string("out") + threads);
    const auto r = run_with("SWIVEL_THREADS", threads, "study " + study + " -o " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto here = files_in(out);
    if (names.empty()) names = here;
    ASSERT_EQ(here, names) << threads << " threads";
    std::vector<std::string> c;
    for (const auto& n : names) {
      std::string text = slurp(out + "/" + n);
      if (n == "summary.json") {
        // Everything but the stages' wall times ("seconds").
        nlohmann::json j = nlohmann::json::parse(text);
        ASSERT_TRUE(j.contains("seconds"));
        j.erase("seconds");
        text = j.dump(2);
      }
      c.push_back(text);
    }
    contents.push_back(c);
  }
  ASSERT_GE(names.size(), 5u);  // maps, profile, plan, placement, ... and summary.json
  EXPECT_NE(std::find(names.begin(), names.end(), "summary.json"), names.end());
  for (size_t k = 1; k < contents.size(); ++k)
    for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(contents[k][i], contents[0][i]) << names[i] << " run " << k;
}

TEST(Determinism, SweepAndArcsJsonAreTheSameBytesAt1_2_4Threads) {
  const std::vector<std::string> commands = {
      "sweep --position -0.1,-0.1,0.8 --rpy 1.5707963,0,0 --samples 90",
      "arcs --deg --position -0.1,-0.1,0.8 --rpy 90,0,0 --json",
      "ik --position 0.5,0.1,0.6 --rpy 3.14159,0,0 --psi 0.3 --gc all --json",
  };
  for (const auto& cmd : commands) {
    std::string first;
    for (const char* threads : {"1", "2", "4"}) {
      const auto r = run_with("SWIVEL_THREADS", threads, cmd);
      ASSERT_EQ(r.code, 0) << cmd << "\n" << r.err;
      ASSERT_FALSE(r.out.empty());
      EXPECT_EQ(r.out.find("nan"), std::string::npos) << cmd;
      if (first.empty()) first = r.out;
      EXPECT_EQ(r.out, first) << cmd << " at " << threads << " threads";
    }
  }
}

TEST(Determinism, GlPngIsTheSameAt1And2LlvmpipeThreads) {
  const swivel::test::TestDir tmp("swivel_determinism");
  std::string first;
  for (const char* threads : {"1", "2"}) {
    const std::string png = tmp.file(std::string("gl") + threads + ".png");
    const auto r = run_with("LP_NUM_THREADS", threads,
                            "render --q 0,0.5,0,-1.2,0,0.8,0 --backend gl --size 160x120 --overlays all -o " + png);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string bytes = slurp(png);
    ASSERT_GT(bytes.size(), 100u);
    if (first.empty()) first = bytes;
    EXPECT_EQ(bytes, first) << "LP_NUM_THREADS=" << threads;
  }
}

TEST(Determinism, EmbreePngIsTheSameFromRunToRun) {
  // swivel render has no thread option: Embree uses every core here; the
  // library test Embree.SameImageWhateverTheThreadCount varies the count.
  const swivel::test::TestDir tmp("swivel_determinism");
  std::string first;
  for (int run = 0; run < 2; ++run) {
    const std::string png = tmp.file("embree" + std::to_string(run) + ".png");
    const auto r = run_swivel("render --q 0,0.5,0,-1.2,0,0.8,0 --backend embree --size 96x72 --spp 2 --overlays all -o " + png);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string bytes = slurp(png);
    ASSERT_GT(bytes.size(), 100u);
    if (first.empty()) first = bytes;
    EXPECT_EQ(bytes, first) << "run " << run;
  }
}
