#include "viewer/spoken_prompt.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

#include "core/find_program.h"

extern char** environ;

namespace smart {

SpeechOutput::SpeechOutput() : program_(findProgram("espeak-ng").string()) {}

SpeechOutput::~SpeechOutput() {
  if (child_ <= 0) return;
  kill(child_, SIGTERM);  // the person has quit: no need to finish the sentence
  waitpid(child_, nullptr, 0);
}

void SpeechOutput::poll() {
  if (child_ > 0 && waitpid(child_, nullptr, WNOHANG) == child_) child_ = -1;
}

void SpeechOutput::say(const std::string& text) {
  if (!available()) return;
  if (child_ > 0) {
    kill(child_, SIGTERM);
    waitpid(child_, nullptr, 0);
    child_ = -1;
  }
  // espeak-ng's own messages (no sound device, ALSA) would garble the terminal prompt.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args{program_, "-s", "160", text};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, program_.c_str(), &actions, nullptr, argv.data(), environ) == 0)
    child_ = pid;
  posix_spawn_file_actions_destroy(&actions);
}

std::optional<std::string> TerminalAnswers::next() {
  for (;;) {
    const size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    if (closed_) return std::nullopt;
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    if (::poll(&fd, 1, 0) <= 0 || !(fd.revents & (POLLIN | POLLHUP))) return std::nullopt;
    char chunk[256];
    const ssize_t n = read(STDIN_FILENO, chunk, sizeof chunk);
    if (n <= 0) {
      closed_ = true;
      return std::nullopt;
    }
    buffer_.append(chunk, static_cast<size_t>(n));
  }
}

}  // namespace smart
