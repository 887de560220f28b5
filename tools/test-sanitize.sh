#!/usr/bin/env bash
# The whole test suite (ctest) under AddressSanitizer + UndefinedBehaviorSanitizer,
# in build-asan/ (-DSWIVEL_SANITIZE=ON; -O1 -g1 with assertions, Eigen's included).
# Any sanitizer report fails the test it happens in: UBSan does not recover,
# ASan aborts, LeakSanitizer exits non-zero at the end of each process.
# Suppressions: tools/sanitizer/lsan.supp (each entry says why).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
tools/install-deps.sh
jobs=${SWIVEL_JOBS:-$(nproc)}
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DSWIVEL_SANITIZE=ON -DSWIVEL_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$jobs"
# detect_leaks is on by default on x86-64 Linux; say it anyway.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizer/lsan.supp:print_suppressions=0"
# Excluded under ASan, with the reason: each of these test processes runs a
# whole `swivel report` (both studies, every figure and render: about 15 s
# in Release, about 7 min under ASan on 2 cores) only to read the PDF's text.
# Report.BadStudyExitsTwoAndLeavesNoPdf runs its error path under ASan; the
# Release run (tools/test.sh) runs all of them.
slow_under_asan='^Report\.(EverySectionTitleIsInTheText|PathArcFiguresAreThereForBothStudies|FindingsCarryTheLibrarysNumbers|ClearanceChartOfTheBestPlacementCarriesTheLibrarysNumbers)$'
# Also excluded under ASan since the shipped studies run in their cell
# (issue 15: table, wall, self-collision; ~20 s for seed 000 in Release, the
# collision tests ~25x slower under ASan): the tests that run the whole seed
# 000 study (its placement search) to check what they draw or report — the
# default report, the GUI's click-through and playback, render --study's
# fallback and path arcs, the seed's claims — and two sampling checks of the
# study adapter against FCL. Under ASan the same code runs on the small
# study with a stand-in cell (StudyFeasibility.*) and in the collision tests;
# the Release run (tools/test.sh) runs all of them.
slow_under_asan="$slow_under_asan|^(Report\.DefaultReportIsWrittenWithPagesAndFigures|GuiWindow\.AUserClicksThroughEveryPanel|GuiState\.Seed000PlaybackFollowsTheBestPlacement|RenderCli\.(StudyWithoutAPlanAtItsPlacementFallsBackToTheBestPlacement|StudyDrawsPathArcsAtAChosenPathPointWithBothBackends)|Seed000Claims\..*|StudyEnvironment\.(AdapterAnswersAsTheScene|AttachedObstacleFollowsTheMotion))$"
# Not run under ASan, with the reason: the Python tests load the module into
# Debian's uninstrumented /usr/bin/python3 (an ASan-built .so cannot load
# there without preloading the runtime), and the install test builds
# examples/cpp against the installed libraries without the sanitizer flags
# they were compiled with (it links, by design, as another project would).
# Both run in the Release pass (tools/test.sh).
not_under_asan='^(Install\.ExampleBuildsAgainstTheInstalledPackage|python_.*)$'

# Run with LeakSanitizer off, with the reason: the GLX path of `swivel gui`
# (GLFW -> libGL -> Mesa's DRI driver, unloaded again at glfwTerminate)
# leaves ~5 kB of strdup'ed strings allocated inside the unloaded driver;
# LSan then sees "<unknown module>" frames only, which no suppression can
# name (both window runs that end by --screenshot hit it). ASan and UBSan stay on; swivel's own GL code is leak-checked through
# OSMesa by the render tests (GuiWindow.AUserClicksThroughEveryPanel, LSan-clean, runs in the Release pass only now).
# EnvironmentCli.GuiScreenshotShowsCollisionsByCause ends its two window runs by --screenshot too.
gl_window_leak='^(GuiWindow\.(ScreenshotUnderXvfbMatchesTheGolden|StudyStartsAtThePathsFirstPoint)|EnvironmentCli\.GuiScreenshotShowsCollisionsByCause)$'
cd build-asan
status=0
ctest --output-on-failure -j"$jobs" --timeout 1500 -E "$slow_under_asan|$not_under_asan|$gl_window_leak" "$@" || status=1
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --output-on-failure --timeout 1500 -R "$gl_window_leak" || status=1
exit $status
