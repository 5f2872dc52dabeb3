#ifndef BAYES_IMITATION_SERIAL_PSEUDO_TERMINAL_H_
#define BAYES_IMITATION_SERIAL_PSEUDO_TERMINAL_H_

#include <string>

namespace bayes_imitation {
namespace serial {

// The device side of an emulated serial device: a pseudo-terminal
// (posix_openpt) in raw mode whose slave a driver opens like /dev/ttyUSB0,
// optionally behind a symlink that is re-pointed after every replug (a udev
// name). The emulator reads and writes the non-blocking master.
class PseudoTerminal {
 public:
  explicit PseudoTerminal(std::string link_path = "") : link_path_(std::move(link_path)) {}
  ~PseudoTerminal() { Close(); }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  // Creates a new device (and points the link at it); false with a message.
  bool Open(std::string* error);
  // Removes the device (the link too, if it still points at it): to a driver
  // this is an unplug.
  void Close();

  bool is_open() const { return master_fd_ >= 0; }
  int master_fd() const { return master_fd_; }
  const std::string& slave_path() const { return slave_path_; }
  const std::string& link_path() const { return link_path_; }

  // Writes all of `data` to the master, waiting at most `timeout_ms` for a
  // slow reader (a real line drops what nobody reads); false if cut short.
  bool Write(const std::string& data, int timeout_ms = 200);

 private:
  const std::string link_path_;
  int master_fd_ = -1;
  int slave_fd_ = -1;  // held open so the master never sees a hang-up between clients
  std::string slave_path_;
};

}  // namespace serial
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SERIAL_PSEUDO_TERMINAL_H_
