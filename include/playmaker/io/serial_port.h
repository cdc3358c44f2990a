#pragma once
// A raw serial port (termios): 8 data bits, no parity, one stop bit, no flow control,
// non-blocking. Owns its file descriptor: movable, not copyable.

#include <cstdint>
#include <span>
#include <string>

namespace playmaker::io {

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;

  // Opens `device` at `baud` (one of the standard rates). On failure returns false and says why
  // in `*error` ("/dev/ttyUSB0: No such file or directory").
  [[nodiscard]] bool open(const std::string& device, int baud, std::string* error);
  void close();
  [[nodiscard]] bool is_open() const { return fd_ >= 0; }

  enum class WriteStatus { kOk, kBusy, kFailed };
  // Writes what the driver takes now, without waiting; how many bytes it took goes to `*written`.
  // kBusy: the output buffer is full and not all was written (the caller keeps the rest: a
  // packet cut in the middle must be finished before anything else goes out). kFailed: the port
  // is gone.
  [[nodiscard]] WriteStatus write(std::span<const std::uint8_t> bytes, std::size_t* written,
                                  std::string* error);
  // Reads what is there without waiting (0: nothing yet); -1 when the port failed or hung up.
  [[nodiscard]] long read(std::span<std::uint8_t> buffer, std::string* error);

 private:
  int fd_ = -1;
};

// Whether `baud` is a rate termios knows.
[[nodiscard]] bool is_supported_baud(int baud);

}  // namespace playmaker::io
