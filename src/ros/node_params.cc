#include "bayes_imitation/ros/node_params.h"

#include <cmath>
#include <sstream>

namespace bayes_imitation {

template <typename T>
bool ParamReader::ReadIfSet(const std::string& name, const char* type, T* value) const {
  if (!nh_.hasParam(name)) return false;
  if (!nh_.getParam(name, *value)) Fail(name, std::string("expected ") + type);
  return true;
}

void ParamReader::Fail(const std::string& name, const std::string& message) const {
  throw ParameterError("parameter " + nh_.resolveName(name) + ": " + message);
}

std::string ParamReader::String(const std::string& name, const std::string& fallback) const {
  std::string value = fallback;
  ReadIfSet(name, "a string", &value);
  return value;
}

bool ParamReader::Bool(const std::string& name, bool fallback) const {
  bool value = fallback;
  ReadIfSet(name, "true or false", &value);
  return value;
}

int ParamReader::Int(const std::string& name, int fallback, int min, int max) const {
  int value = fallback;
  if (ReadIfSet(name, "an integer", &value) && (value < min || value > max)) {
    std::ostringstream message;
    message << value << " must be ";
    if (max == INT_MAX) {
      message << ">= " << min;
    } else if (min == INT_MIN) {
      message << "<= " << max;
    } else {
      message << "in [" << min << ", " << max << "]";
    }
    Fail(name, message.str());
  }
  return value;
}

std::optional<double> ParamReader::OptionalNumber(const std::string& name, NumberRange range) const {
  double value = 0.0;
  if (!ReadIfSet(name, "a number", &value)) return std::nullopt;
  const char* rule = nullptr;
  if (!std::isfinite(value)) rule = "finite";
  else if (range == NumberRange::kNonNegative && value < 0.0) rule = ">= 0";
  else if (range == NumberRange::kPositive && !(value > 0.0)) rule = "> 0";
  if (rule != nullptr) {
    std::ostringstream message;
    message << value << " must be " << rule;
    Fail(name, message.str());
  }
  return value;
}

double ParamReader::Number(const std::string& name, double fallback, NumberRange range) const {
  return OptionalNumber(name, range).value_or(fallback);
}

}  // namespace bayes_imitation
