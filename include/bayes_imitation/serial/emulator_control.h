#ifndef BAYES_IMITATION_SERIAL_EMULATOR_CONTROL_H_
#define BAYES_IMITATION_SERIAL_EMULATOR_CONTROL_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace bayes_imitation {
namespace serial {

// The faults both emulated devices (URG laser, ARCOS base) inject on
// command, named by the words of their control channel.
enum class LinkFault {
  kBadChecksum,  // "bad_checksum [N]"
  kTruncated,    // "truncate [N]"
  kGarbage,      // "garbage [N]"
  kSilence,      // "silence [S]"
  kDisconnect,   // "disconnect [S]"
};

struct FaultCommand {
  LinkFault fault = LinkFault::kBadChecksum;
  std::string word;
  // A count, or seconds for silence and disconnect; when not given, 1 and 2 s.
  double amount = 1.0;
  bool amount_given = false;
};

// Parses one control line, "WORD [AMOUNT]" with a non-negative AMOUNT;
// nullopt with *message (naming the line, or listing the words) when it is
// not a command.
std::optional<FaultCommand> ParseFaultCommand(const std::string& line, std::string* message);

// The faults an emulator still has to inject (its mutex guards them): the
// packets (scans, SIPs) to spoil, the garbage before the next one, and the
// silence and unplugging still to come.
struct PendingFaults {
  int bad_checksum = 0;
  int truncated = 0;
  int garbage = 0;  // lines or bytes, as the device sends garbage
  double silence_s = 0.0;
  double disconnect_s = 0.0;

  // One injected fault: `amount` packets (rounded, at least 1) or seconds.
  void Add(LinkFault fault, double amount);
  // The fault of the next packet (a bad checksum before a truncation; none:
  // nullopt), taken off the count.
  std::optional<LinkFault> TakePacketFault();
  // The garbage due before the next packet, then none.
  int TakeGarbage();
  // The unplugging and silence due now, then none.
  void TakeOutages(double* disconnect_s, double* silence_s);
};

// SIGINT and SIGTERM end ControlChannels::Run; SIGPIPE is ignored (a reader
// of a device may go away). Call before starting an emulator.
void InstallStopSignals();

// The control side of an emulator executable: lines from stdin and from named
// pipes, each given to its device's handler, the handler's message printed as
// "WHO: message" (stdout when it applied, stderr when not). "quit" on any of
// them ends Run. The pipes are closed and removed on destruction.
class ControlChannels {
 public:
  // Applies a line; false with a message when it is not a command.
  using Handler = std::function<bool(const std::string& line, std::string* message)>;

  ControlChannels() = default;
  ~ControlChannels();
  ControlChannels(const ControlChannels&) = delete;
  ControlChannels& operator=(const ControlChannels&) = delete;

  void AddStdin(const std::string& who, Handler handler);
  // Creates the named pipe `path` (or takes the existing one) and opens it
  // read-write, so it never reads end-of-file between writers. False with
  // *error when `path` is something else or cannot be made or opened.
  bool AddFifo(const std::string& path, const std::string& who, Handler handler, std::string* error);
  // Polls every channel until "quit" or a stop signal.
  void Run();

 private:
  struct Channel {
    int fd = -1;
    std::string fifo_path;  // empty for stdin
    std::string who;
    Handler handler;
    std::string pending;
    bool closed = false;
  };
  // Reads what `channel` has and applies its complete lines; false on quit.
  static bool Read(Channel* channel);

  std::vector<Channel> channels_;
};

}  // namespace serial
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SERIAL_EMULATOR_CONTROL_H_
