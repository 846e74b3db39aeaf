// Test support: a private X server (Xvfb, 24-bit screen) for window tests, started on a free
// display number (-displayfd) and stopped with the object.
#pragma once

#include <sys/types.h>

#include <string>

namespace smart::test {

class XvfbServer {
 public:
  // Starts Xvfb; when it is not installed or does not come up, ok() is false and reason() says why.
  XvfbServer();
  ~XvfbServer();
  XvfbServer(const XvfbServer&) = delete;
  XvfbServer& operator=(const XvfbServer&) = delete;

  bool ok() const { return !display_.empty(); }
  const std::string& display() const { return display_; }  // ":N"
  const std::string& reason() const { return reason_; }

 private:
  pid_t pid_ = -1;
  std::string display_, reason_;
};

}  // namespace smart::test
