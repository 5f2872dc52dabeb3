#ifndef BAYES_IMITATION_CORE_IO_FILE_LINE_ERROR_H_
#define BAYES_IMITATION_CORE_IO_FILE_LINE_ERROR_H_

#include <cstdint>
#include <stdexcept>
#include <string>

namespace bayes_imitation {

// "FILE:LINE: FIELD: message", the shape of every input error of the core.
std::string FormatFileLineError(const std::string& file, int64_t line, const std::string& field,
                                const std::string& message);

// An input file that cannot be read, written or is invalid, with where: the
// file, the line (1-based, 0 when not about a line) and the field. The model
// file, scan log, robot file and world file errors derive from it, so one
// catch handles them all.
class FileLineError : public std::runtime_error {
 public:
  FileLineError(const std::string& file, int64_t line, const std::string& field,
                const std::string& message);
  const std::string& file() const { return file_; }
  int64_t line() const { return line_; }
  const std::string& field() const { return field_; }
  // The message without "FILE:LINE: FIELD: " (to re-raise it as another error).
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int64_t line_;
  std::string field_;
  std::string message_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_IO_FILE_LINE_ERROR_H_
