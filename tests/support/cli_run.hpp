// Runs the built swivel binary and captures its exit code, stdout and
// stderr (also under xvfb-run, for the explorer); a scratch folder per test.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace swivel::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// `args` is appended to the binary path as given to /bin/sh.
inline CliResult run_swivel(const std::string& args) {
  char tmpl[] = "/tmp/swivel_cli_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd >= 0) close(fd);
  const std::string err_path = tmpl;
  const std::string cmd = std::string(SWIVEL_BINARY) + " " + args + " 2>" + err_path + " </dev/null";
  CliResult r;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  r.err = slurp(err_path);
  std::remove(err_path.c_str());
  return r;
}

// `command -v name` finds it.
inline bool have_command(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}
inline bool have_xvfb_run() { return have_command("xvfb-run"); }

// The binary under `xvfb-run -a` on a screen of `screen` (WxHxDEPTH), `args`
// as given to /bin/sh, stdout and stderr into `log`; std::system's status.
inline int run_swivel_under_xvfb(const std::string& args, const std::string& log,
                                 const std::string& screen = "1600x1000x24") {
  const std::string cmd = "xvfb-run -a -s \"-screen 0 " + screen + "\" " + std::string(SWIVEL_BINARY) + " " + args +
                          " > " + log + " 2>&1";
  return std::system(cmd.c_str());
}

// A fresh folder for one test, <tmp>/<prefix>_<pid>_<test name>, removed
// with it.
struct TestDir {
  std::filesystem::path path;
  explicit TestDir(const std::string& prefix) {
    path = std::filesystem::temp_directory_path() /
           (prefix + "_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TestDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
  // Writes `text` to the file `name` in it; its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }
  // The entries in it, or only those whose extension is `extension` (".png").
  size_t count(const std::string& extension = "") const {
    size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(path))
      n += extension.empty() || e.path().extension() == extension;
    return n;
  }
};

// Number of lines in a string (a one-line error has exactly one).
inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace swivel::test
