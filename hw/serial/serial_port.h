// SerialPort: a raw POSIX serial device (termios, 8N1, no flow control) for the head's link.
// In: bytes to write. Out: bytes read within a timeout. Owns the file descriptor.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace smart {

class SerialPort {
 public:
  // Opens and configures device; throws SmartError naming the device or the unsupported baud.
  SerialPort(const std::string& device, int baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(const uint8_t* data, size_t length);
  // Reads what is available, waiting up to timeout for the first byte; 0 on timeout.
  size_t read(uint8_t* data, size_t capacity, std::chrono::microseconds timeout);
  // Drops bytes received but not read yet.
  void discardInput();
  const std::string& device() const { return device_; }

 private:
  std::string device_;
  int fd_ = -1;
};

}  // namespace smart
