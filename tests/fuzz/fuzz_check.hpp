// What every fuzz target checks of an InputError: one line naming where.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace swivel::fuzz {

// Aborts (a libFuzzer crash, with the input saved) when `ok` is false.
inline void require(bool ok, const char* what, const std::string& detail = "") {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %s %s\n", what, detail.c_str());
  std::abort();
}

// "PREFIX…" and a single line, as the README promises for bad input.
inline void check_message(const std::string& msg, const std::string& prefix) {
  require(msg.rfind(prefix, 0) == 0, "error message does not start with", prefix + " | " + msg);
  require(msg.find('\n') == std::string::npos, "error message is not one line:", msg);
  require(!msg.empty() && msg.size() < 4000, "error message empty or too long", std::to_string(msg.size()));
}

}  // namespace swivel::fuzz
