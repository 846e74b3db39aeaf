// BenchProcess: smart_hw_bench as a child process for hardware-in-the-loop tests: its pty path,
// commands to its stdin, and its event lines ("t=SECONDS ...") from its stdout.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace smart::test {

class BenchProcess {
 public:
  // Starts the bench with extra arguments and waits for its "pty PATH" line.
  explicit BenchProcess(const std::vector<std::string>& arguments);
  ~BenchProcess();
  BenchProcess(const BenchProcess&) = delete;
  BenchProcess& operator=(const BenchProcess&) = delete;

  const std::string& pty() const { return pty_; }
  void command(const std::string& line);
  // The first line (from now on, or among those not yet consumed) that satisfies match.
  std::optional<std::string> waitFor(const std::function<bool(const std::string&)>& match,
                                     std::chrono::milliseconds timeout);
  // Simulated time of an event line "t=SECONDS ...".
  static double timeOf(const std::string& line);

 private:
  bool readLine(std::string& line, std::chrono::milliseconds timeout);

  pid_t pid_ = -1;
  int to_bench_ = -1, from_bench_ = -1;
  std::string pending_, pty_;
};

}  // namespace smart::test
