#ifndef BAYES_IMITATION_SERIAL_SERIAL_PORT_H_
#define BAYES_IMITATION_SERIAL_SERIAL_PORT_H_

#include <chrono>
#include <memory>
#include <string>
#include <string_view>

namespace bayes_imitation {
namespace serial {

// Outcome of reading one line (ReadLine) or some bytes (ReadBytes).
enum class ReadStatus {
  kLine,     // a line arrived (without its LF / CR), or bytes arrived (ReadBytes)
  kTimeout,  // nothing complete before the deadline, or woken by the wake fd
  kError,    // read error or device gone (unplugged, pty closed)
};

// A byte stream split into lines (the URG's SCIP 2.0); the session talks
// through this so the protocol does not depend on termios.
class TransportInterface {
 public:
  virtual ~TransportInterface() = default;

  // Writes all of `data`; false with a message on error.
  virtual bool Write(std::string_view data, std::string* error) = 0;
  // Reads one line terminated by LF (CR and CRLF also end a line).
  virtual ReadStatus ReadLine(std::chrono::steady_clock::time_point deadline, std::string* line,
                              std::string* error) = 0;
  // Drops everything received and not yet read.
  virtual void DiscardInput() = 0;
};

// A serial port (RS-232, USB-serial or USB-ACM) in raw 8N1 mode via termios,
// shared by the URG driver (lines) and the ARCOS base driver (binary packets).
class SerialPort : public TransportInterface {
 public:
  // Opens `path` at `baud` (19200, 38400, 57600, 115200, ...); nullptr with a
  // message naming the path on failure.
  static std::unique_ptr<SerialPort> Open(const std::string& path, int baud, std::string* error);
  ~SerialPort() override;

  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  bool Write(std::string_view data, std::string* error) override;
  ReadStatus ReadLine(std::chrono::steady_clock::time_point deadline, std::string* line,
                      std::string* error) override;
  void DiscardInput() override;

  // Appends the bytes that arrive before `deadline` to `out` (at least one:
  // returns as soon as some came). kTimeout when none came in time, or at
  // once when `wake_fd` (>= 0, e.g. a pipe) becomes readable: another thread
  // wants the caller back. Bytes ReadLine buffered come first.
  ReadStatus ReadBytes(std::chrono::steady_clock::time_point deadline, std::string* out,
                       std::string* error, int wake_fd = -1);

  // Changes the port's bit rate; false with a message if unsupported.
  bool SetBaud(int baud, std::string* error);
  const std::string& path() const { return path_; }

 private:
  SerialPort(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}

  // Longest line kept before it is returned unterminated (garbage protection).
  static constexpr size_t kMaxLineBytes = 4096;

  int fd_;
  std::string path_;
  std::string buffer_;  // bytes read but not yet returned
  bool last_was_cr_ = false;
};

}  // namespace serial
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SERIAL_SERIAL_PORT_H_
