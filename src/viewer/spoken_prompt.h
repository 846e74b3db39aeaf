// The head's spoken question, as the real SMART head asked its supervisor: text spoken through
// espeak-ng in a child process (the loop never waits for it) and answers typed at the terminal,
// read without blocking. Without espeak-ng the questions are only printed.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

namespace smart {

class SpeechOutput {
 public:
  // Looks for espeak-ng on PATH; available() says whether it was found.
  SpeechOutput();
  ~SpeechOutput();  // stops a question still being spoken
  SpeechOutput(const SpeechOutput&) = delete;
  SpeechOutput& operator=(const SpeechOutput&) = delete;

  bool available() const { return !program_.empty(); }
  // Speaks text in the background; a question still being spoken is cut off first.
  void say(const std::string& text);
  // Reaps a finished child (call once per frame).
  void poll();

 private:
  std::string program_;
  pid_t child_ = -1;
};

// Lines typed on standard input, taken without blocking (poll(2) and read(2) on fd 0).
class TerminalAnswers {
 public:
  // The next complete line without its newline, or nothing when none has been typed yet.
  std::optional<std::string> next();
  bool closed() const { return closed_; }

 private:
  std::string buffer_;
  bool closed_ = false;
};

}  // namespace smart
