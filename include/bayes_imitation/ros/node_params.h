#ifndef BAYES_IMITATION_ROS_NODE_PARAMS_H_
#define BAYES_IMITATION_ROS_NODE_PARAMS_H_

#include <climits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <ros/console.h>
#include <ros/node_handle.h>

namespace bayes_imitation {

// The exit code of every node whose parameter is missing, of the wrong type
// or out of range (the tools' exit code for a bad command line).
inline constexpr int kBadParameterExit = 2;

// A bad parameter; what() reads "parameter /node/name: why".
class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which numbers a parameter accepts (always finite).
enum class NumberRange { kAny, kNonNegative, kPositive };

// Reads a node's private parameters one way in every node: an unset
// parameter takes its default; one set with the wrong type or value throws
// ParameterError naming it.
class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  std::string String(const std::string& name, const std::string& fallback) const;
  bool Bool(const std::string& name, bool fallback) const;
  int Int(const std::string& name, int fallback, int min = INT_MIN, int max = INT_MAX) const;
  double Number(const std::string& name, double fallback, NumberRange range = NumberRange::kAny) const;
  // Unset: nullopt.
  std::optional<double> OptionalNumber(const std::string& name,
                                       NumberRange range = NumberRange::kAny) const;
  // A string parameter that must be one of `choices` (name, value).
  template <typename T>
  T Choice(const std::string& name, const std::string& fallback,
           const std::vector<std::pair<std::string, T>>& choices) const {
    const std::string text = String(name, fallback);
    std::string known;
    for (const auto& [choice, value] : choices) {
      if (choice == text) return value;
      known += (known.empty() ? "" : " or ") + choice;
    }
    Fail(name, "'" + text + "' is not " + known);
  }

  // Throws ParameterError("parameter /node/name: message").
  [[noreturn]] void Fail(const std::string& name, const std::string& message) const;
  std::string Resolve(const std::string& name) const { return nh_.resolveName(name); }

 private:
  template <typename T>
  bool ReadIfSet(const std::string& name, const char* type, T* value) const;

  ros::NodeHandle nh_;
};

// A node's options as `read` gives them (it throws ParameterError), or
// nullopt after logging "NODE: message" (ROS_FATAL); the node then exits with
// kBadParameterExit. One way for every node's main().
template <typename Read>
auto ReadNodeOptions(const char* node, Read read) -> std::optional<decltype(read())> {
  try {
    return read();
  } catch (const ParameterError& e) {
    ROS_FATAL("%s: %s", node, e.what());
    return std::nullopt;
  }
}

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ROS_NODE_PARAMS_H_
