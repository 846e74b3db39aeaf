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

void runLocalParts(const std::vector<std::string>& args, int parts, int jobs,
                   const std::filesystem::path& parts_dir) {
  std::filesystem::create_directories(parts_dir);
  std::map<pid_t, int> running;  // pid -> part
  std::vector<std::string> failed;
  int next = 0, done = 0;
  auto start = [&](int k) {
    std::vector<std::string> child = args;
    const std::string out = (parts_dir / std::to_string(k)).string();
    child.insert(child.end(),
                 {"--shard", std::to_string(k) + "/" + std::to_string(parts), "--out", out});
    std::vector<char*> argv;
    for (std::string& a : child) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = (parts_dir / (std::to_string(k) + ".log")).string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
      throw SmartError("eval: cannot start part " + std::to_string(k) + ": " + std::strerror(rc));
    running[pid] = k;
  };
  while (done < parts) {
    while (next < parts && static_cast<int>(running.size()) < jobs) start(next++);
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0)
      throw SmartError(std::string("eval: waiting for the parts: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const int k = it->second;
    running.erase(it);
    ++done;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::fprintf(stderr, "[parts %d/%d] part %d/%d %s\n", done, parts, k, parts,
                 ok ? "done" : "FAILED");
    if (!ok)
      failed.push_back(std::to_string(k) + "/" + std::to_string(parts) + " (" +
                       lastLine(parts_dir / (std::to_string(k) + ".log")) + ")");
  }
  if (!failed.empty()) {
    std::string list;
    for (const std::string& f : failed) list += (list.empty() ? "" : "; ") + f;
    throw SmartError("eval: " + std::to_string(failed.size()) + " of " + std::to_string(parts) +
                     " parts failed, logs in " + parts_dir.string() + ": " + list);
  }
}

}  // namespace smart::cli
