#include "viewer/xvfb_server.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

#include "core/find_program.h"

extern char** environ;

namespace smart::test {

XvfbServer::XvfbServer() {
  const std::string xvfb = findProgram("Xvfb").string();
  if (xvfb.empty()) {
    reason_ = "Xvfb is not installed (scripts/setup installs xvfb)";
    return;
  }
  int fds[2];
  if (pipe(fds) != 0) {
    reason_ = "pipe failed";
    return;
  }
  // Xvfb writes the display number it took to -displayfd; its own chatter goes to /dev/null.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args{xvfb,        "-displayfd", std::to_string(fds[1]),
                                "-screen",   "0",          "1920x1080x24",
                                "-nolisten", "tcp",        "-noreset"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, xvfb.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    pid_ = -1;
    reason_ = "cannot start " + xvfb;
    return;
  }
  std::string number;
  for (;;) {
    pollfd p{fds[0], POLLIN, 0};
    if (poll(&p, 1, 15000) <= 0) break;  // no answer within 15 s
    char c;
    if (read(fds[0], &c, 1) != 1 || c == '\n') break;
    number += c;
  }
  close(fds[0]);
  if (number.empty()) {
    reason_ = "Xvfb did not start (no display number within 15 s)";
    return;
  }
  display_ = ":" + number;
}

XvfbServer::~XvfbServer() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  waitpid(pid_, nullptr, 0);
}

}  // namespace smart::test
