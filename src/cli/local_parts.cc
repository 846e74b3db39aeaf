#include "cli/local_parts.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

#include "core/error.h"

extern char** environ;

namespace smart::cli {
namespace {

std::vector<std::string>& storedCommandLine() {
  static std::vector<std::string> args;
  return args;
}

std::string lastLine(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

void setCommandLine(int argc, char** argv) { storedCommandLine().assign(argv, argv + argc); }

const std::vector<std::string>& commandLine() { return storedCommandLine(); }

std::vector<std::string> withoutOptions(const std::vector<std::string>& args,
                                        const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args.size(); ++i) {
    bool dropped = false;
    for (const std::string& name : names) {
      if (args[i] == name) {
        ++i;  // and its value
        dropped = true;
        break;
      }
      if (args[i].starts_with(name + "=")) {
        dropped = true;
        break;
      }
    }
    if (!dropped) out.push_back(args[i]);
  }
  return out;
}

std::vector<ChildFailure> runChildren(const std::vector<ChildRun>& children, int jobs,
                                      const std::string& what) {
  std::map<pid_t, size_t> running;  // pid -> child
  std::vector<ChildFailure> failed;
  size_t next = 0, done = 0;
  const size_t n = children.size();
  auto start = [&](size_t i) {
    std::vector<std::string> args = children[i].args;
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = children[i].log.string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
      throw SmartError("cannot start " + what + " " + children[i].name + ": " + std::strerror(rc));
    running[pid] = i;
  };
  while (done < n) {
    while (next < n && static_cast<int>(running.size()) < jobs) start(next++);
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) throw SmartError("waiting for the " + what + ": " + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t index = it->second;
    const ChildRun& c = children[index];
    running.erase(it);
    ++done;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::fprintf(stderr, "[%s %zu/%zu] %s %s\n", what.c_str(), done, n, c.name.c_str(),
                 ok ? "done" : "FAILED");
    if (!ok) failed.push_back({index, lastLine(c.log)});
  }
  return failed;
}

std::string describeFailures(const std::vector<ChildRun>& children,
                             const std::vector<ChildFailure>& failures) {
  std::string list;
  for (const ChildFailure& f : failures)
    list += (list.empty() ? "" : "; ") + children[f.index].name + " (" + f.last_log_line + ")";
  return list;
}

void runLocalParts(const std::vector<std::string>& args, int parts, int jobs,
                   const std::filesystem::path& parts_dir) {
  std::filesystem::create_directories(parts_dir);
  std::vector<ChildRun> children;
  for (int k = 0; k < parts; ++k) {
    ChildRun c{args, parts_dir / (std::to_string(k) + ".log"),
               "part " + std::to_string(k) + "/" + std::to_string(parts)};
    c.args.insert(c.args.end(), {"--shard", std::to_string(k) + "/" + std::to_string(parts),
                                 "--out", (parts_dir / std::to_string(k)).string()});
    children.push_back(std::move(c));
  }
  const std::vector<ChildFailure> failed = runChildren(children, jobs, "parts");
  if (!failed.empty())
    throw SmartError("eval: " + std::to_string(failed.size()) + " of " + std::to_string(parts) +
                     " parts failed, logs in " + parts_dir.string() + ": " +
                     describeFailures(children, failed));
}

}  // namespace smart::cli
