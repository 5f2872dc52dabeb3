#ifndef BAYES_IMITATION_URG_URG_SESSION_H_
#define BAYES_IMITATION_URG_URG_SESSION_H_

#include <chrono>
#include <string>
#include <vector>

#include "bayes_imitation/urg/scip_codec.h"
#include "bayes_imitation/urg/serial_port.h"

namespace bayes_imitation {
namespace urg {

// Outcome of a SCIP exchange.
struct UrgResult {
  enum class Code {
    kOk,
    kTimeout,      // no (complete) reply in time
    kIoError,      // read/write error, device gone
    kChecksum,     // a line failed its checksum: the reply is dropped
    kMalformed,    // garbled or unexpected reply
    kDeviceError,  // the sensor answered with an error status
  };
  Code code = Code::kOk;
  std::string message;

  bool ok() const { return code == Code::kOk; }
  static UrgResult Ok() { return {}; }
};

// Name of a result code ("timeout", "checksum", ...).
const char* ToString(UrgResult::Code code);

// VV reply.
struct VersionInfo {
  std::string vendor, product, firmware, protocol, serial;
  int bad_checksum_lines = 0;  // tolerated: some units get SERI wrong
  int unparsed_lines = 0;      // tolerated: some units add a line
};

// II reply.
struct SensorState {
  std::string laser;     // LASR
  std::string mode;      // MESM
  std::string status;    // STAT
};

// One scan as received.
struct RawScan {
  ScanValues values;
  std::chrono::system_clock::time_point received;  // when its first line arrived
};

// The SCIP 2.0 conversation with one connected URG: commands, replies and the
// MD stream, over any transport. No retries here; the driver decides.
class UrgSession {
 public:
  // `transport` must outlive the session; `timeout_s` bounds each reply.
  UrgSession(TransportInterface* transport, double timeout_s);

  // Stops any scan stream (QT) and makes sure the sensor speaks SCIP 2.0,
  // switching from SCIP 1.1 if it answered "E" and leaving time-adjust mode
  // (TM2) if it answered "0E". `switched` tells whether SCIP 1.1 was left.
  UrgResult EnterScip2(bool* switched);
  UrgResult ReadVersion(VersionInfo* version);         // VV
  UrgResult ReadParameters(UrgParameters* params);     // PP (strict checksums)
  UrgResult ReadState(SensorState* state);             // II
  UrgResult LaserOn();                                 // BM ("already on" is fine)
  UrgResult LaserOff();                                // QT
  UrgResult Reset();                                   // RS
  UrgResult SetBitRate(int baud);                      // SS

  // MD/MS: starts continuous scanning; read the scans with ReadScan.
  UrgResult StartScanning(const ScanRequest& request);
  // The next scan of the stream. Checksum or garbled lines drop the scan
  // (kChecksum / kMalformed); the stream goes on.
  UrgResult ReadScan(RawScan* scan);
  // GD/GS: one scan (the laser must be on).
  UrgResult SingleScan(const ScanRequest& request, RawScan* scan);

 private:
  // Lines up to the next empty line (leading empty lines are skipped).
  UrgResult ReadBlock(std::chrono::steady_clock::time_point deadline,
                      std::vector<std::string>* block,
                      std::chrono::system_clock::time_point* first_line_time);
  // Sends `command` and returns its reply, skipping blocks that echo something
  // else (scans still streaming, stale replies).
  UrgResult Command(const std::string& command, ScipReply* reply,
                    std::chrono::system_clock::time_point* received = nullptr);
  UrgResult KeyValueCommand(const std::string& command, KeyValueLines* lines);
  // Turns a status into kDeviceError unless it is one of `accepted`.
  static UrgResult CheckStatus(const ScipReply& reply, std::initializer_list<const char*> accepted);

  // Most lines in a block before it counts as garbage.
  static constexpr size_t kMaxBlockLines = 128;

  TransportInterface* transport_;
  std::chrono::steady_clock::duration timeout_;
  ScanRequest stream_request_;
  std::string stream_prefix_;  // echo of the MD command without the scan count
};

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_URG_URG_SESSION_H_
