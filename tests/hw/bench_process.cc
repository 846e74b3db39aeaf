#include "bench_process.h"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

extern char** environ;

namespace smart::test {

BenchProcess::BenchProcess(const std::vector<std::string>& arguments) {
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("bench: pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_addclose(&actions, in[1]);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  std::vector<std::string> args = {SMART_HW_BENCH_PATH};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  close(out[1]);
  to_bench_ = in[1];
  from_bench_ = out[0];
  if (rc != 0) throw std::runtime_error("bench: cannot start " + args[0]);
  const auto line = waitFor([](const std::string& l) { return l.rfind("pty ", 0) == 0; },
                            std::chrono::seconds(10));
  if (!line) throw std::runtime_error("bench: no pty line from " + args[0]);
  pty_ = line->substr(4);
}

BenchProcess::~BenchProcess() {
  if (pid_ > 0) {
    command("quit");
    for (int i = 0; i < 100; ++i) {  // up to 1 s for a clean exit, then end it
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      usleep(10000);
    }
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  if (to_bench_ >= 0) close(to_bench_);
  if (from_bench_ >= 0) close(from_bench_);
}

void BenchProcess::command(const std::string& line) {
  const std::string text = line + "\n";
  if (write(to_bench_, text.data(), text.size()) < 0) {
    // The bench is gone; the caller's next wait fails with a clear message.
  }
}

bool BenchProcess::readLine(std::string& line, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const size_t newline = pending_.find('\n');
    if (newline != std::string::npos) {
      line = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      return true;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{from_bench_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buffer[512];
    const ssize_t n = read(from_bench_, buffer, sizeof buffer);
    if (n <= 0) return false;
    pending_.append(buffer, static_cast<size_t>(n));
  }
}

std::optional<std::string> BenchProcess::waitFor(
    const std::function<bool(const std::string&)>& match, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::string line;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    if (left.count() <= 0 || !readLine(line, left)) return std::nullopt;
    if (match(line)) return line;
  }
}

double BenchProcess::timeOf(const std::string& line) {
  if (line.rfind("t=", 0) != 0) throw std::runtime_error("bench: '" + line + "' has no time");
  return std::strtod(line.c_str() + 2, nullptr);
}

}  // namespace smart::test
