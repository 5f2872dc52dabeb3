#include "bayes_imitation/core/io/file_line_error.h"

namespace bayes_imitation {

std::string FormatFileLineError(const std::string& file, int64_t line, const std::string& field,
                                const std::string& message) {
  return file + ":" + std::to_string(line) + ": " + field + ": " + message;
}

FileLineError::FileLineError(const std::string& file, int64_t line, const std::string& field,
                             const std::string& message)
    : std::runtime_error(FormatFileLineError(file, line, field, message)),
      file_(file),
      line_(line),
      field_(field),
      message_(message) {}

}  // namespace bayes_imitation
