#include "serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace smart {
namespace {

speed_t speedOf(int baud, const std::string& device) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    default:
      throw SmartError("serial: baud " + std::to_string(baud) + " for " + device +
                       " is not one of 9600, 19200, 38400, 57600, 115200, 230400");
  }
}

}  // namespace

SerialPort::SerialPort(const std::string& device, int baud) : device_(device) {
  const speed_t speed = speedOf(baud, device);
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  require(fd_ >= 0, "serial: cannot open " + device + ": " + std::strerror(errno));
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw SmartError("serial: " + device + " is not a terminal device: " + why);
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CRTSCTS | CSTOPB | PARENB);
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw SmartError("serial: cannot configure " + device + ": " + why);
  }
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(const uint8_t* data, size_t length) {
  size_t done = 0;
  while (done < length) {
    const ssize_t n = ::write(fd_, data + done, length - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR)
      throw SmartError("serial: write to " + device_ + " failed: " + std::strerror(errno));
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, 100);
  }
}

size_t SerialPort::read(uint8_t* data, size_t capacity, std::chrono::microseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>((timeout.count() + 999) / 1000);
  const int ready = ::poll(&p, 1, ms);
  if (ready < 0 && errno != EINTR)
    throw SmartError("serial: poll on " + device_ + " failed: " + std::strerror(errno));
  if (ready <= 0) return 0;
  if (p.revents & (POLLERR | POLLNVAL))
    throw SmartError("serial: " + device_ + " reported an error (device gone?)");
  const ssize_t n = ::read(fd_, data, capacity);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw SmartError("serial: read from " + device_ + " failed: " + std::strerror(errno));
  }
  return static_cast<size_t>(n);
}

void SerialPort::discardInput() { tcflush(fd_, TCIFLUSH); }

}  // namespace smart
