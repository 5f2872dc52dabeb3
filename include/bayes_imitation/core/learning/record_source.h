#ifndef BAYES_IMITATION_CORE_LEARNING_RECORD_SOURCE_H_
#define BAYES_IMITATION_CORE_LEARNING_RECORD_SOURCE_H_

#include <cstdint>
#include <string>
#include <vector>

namespace bayes_imitation {

struct ScanLogRecord;

// A stream of learning records (scan + velocities): a scan log, a rosbag, ...
// The learn tool consumes any source through this interface.
class RecordSourceInterface {
 public:
  virtual ~RecordSourceInterface() = default;

  // Reads the next record; false at the end. Throws on bad input (the
  // exception's what() names file, line or message, and field).
  virtual bool Next(ScanLogRecord* record) = 0;

  // Where the records come from, e.g. the file path; stored in model files.
  virtual std::string Description() const = 0;
  // Size of the input in bytes (0 when unknown).
  virtual uint64_t Bytes() const = 0;
  // Bytes consumed so far, for progress lines (0 when unknown).
  virtual uint64_t BytesRead() const { return 0; }
  // Good records returned so far.
  virtual int64_t records_read() const = 0;
  // Bad records dropped so far (only when the source was asked to skip them).
  virtual int64_t bad_records_skipped() const = 0;
  virtual const std::vector<std::string>& bad_record_messages() const = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_RECORD_SOURCE_H_
