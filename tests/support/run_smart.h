// Test support: runs the built `smart` binary ($SMART_BINARY overrides it) as a child process and
// returns its exit code, stdout and stderr, so CLI behaviour is tested end to end.
#pragma once

#include <string>
#include <vector>

namespace smart::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `smart args...` with extra environment entries: "NAME=value" sets NAME (replacing the
// inherited value), "NAME" without '=' removes it.
CommandResult runSmart(const std::vector<std::string>& args,
                       const std::vector<std::string>& extra_env = {});

// The whole content of a file ("" when it cannot be read): for byte-for-byte comparisons.
std::string readFileBytes(const std::string& path);

// A fresh empty folder under the test temp dir, removed by the caller if wanted.
std::string makeTempDir(const std::string& prefix);

}  // namespace smart::test
