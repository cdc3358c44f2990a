#include "playmaker/io/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace playmaker::io {
namespace {

speed_t to_speed(int baud) {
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
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    default:
      return 0;
  }
}

}  // namespace

bool is_supported_baud(int baud) {
  return to_speed(baud) != 0;
}

SerialPort::~SerialPort() {
  close();
}

SerialPort::SerialPort(SerialPort&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

bool SerialPort::open(const std::string& device, int baud, std::string* error) {
  close();
  const speed_t speed = to_speed(baud);
  if (speed == 0) {
    *error = device + ": unsupported baud rate " + std::to_string(baud);
    return false;
  }
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = device + ": " + std::strerror(errno);
    return false;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    *error = device + ": not a serial port (" + std::strerror(errno) + ")";
    ::close(fd);
    return false;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    *error = device + ": cannot configure (" + std::strerror(errno) + ")";
    ::close(fd);
    return false;
  }
  fd_ = fd;
  return true;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

SerialPort::WriteStatus SerialPort::write(std::span<const std::uint8_t> bytes, std::size_t* written,
                                          std::string* error) {
  std::size_t& done = *written;
  done = 0;
  if (fd_ < 0) {
    *error = "port not open";
    return WriteStatus::kFailed;
  }
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return WriteStatus::kBusy;
    *error = n == 0 ? "wrote nothing" : std::strerror(errno);
    return WriteStatus::kFailed;
  }
  return WriteStatus::kOk;
}

long SerialPort::read(std::span<std::uint8_t> buffer, std::string* error) {
  if (fd_ < 0) {
    *error = "port not open";
    return -1;
  }
  if (buffer.empty()) return 0;
  const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
  if (n > 0) return n;
  // With VMIN = VTIME = 0 Linux returns 0 both for "nothing yet" and for a hung-up line (the
  // device or the other end went away); poll() tells them apart.
  if (n == 0) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      *error = "hung up";
      return -1;
    }
    return 0;
  }
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  *error = std::strerror(errno);
  return -1;
}

}  // namespace playmaker::io
