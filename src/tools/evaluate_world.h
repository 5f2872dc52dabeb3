#ifndef BAYES_IMITATION_TOOLS_EVALUATE_WORLD_H_
#define BAYES_IMITATION_TOOLS_EVALUATE_WORLD_H_

#include <string>
#include <vector>

#include "bayes_imitation/sim/odometry_options.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {

// worlds/NAME.yaml of the installed package, then of the source tree; or a path.
std::string FindWorldFile(const std::string& name_or_path);
// A number of a command-line option; UsageError naming the option otherwise.
double ParseDoubleOption(const std::string& option, const std::string& text);
// A non-negative integer option.
long long ParseCountOption(const std::string& option, const std::string& text);
// A count that must also fit `max` (an int member: 1e12 trials must not wrap
// into a negative int); UsageError names the option and the range.
int ParseIntOption(const std::string& option, const std::string& text, int max);
// "5,20,40": ascending positive numbers.
std::vector<double> ParseNumberList(const std::string& option, const std::string& text);

// The odometry options of teach, evaluate and simulate (one definition, one
// help text): --odometry-origin start|world, --odometry-scale-error PCT,
// --odometry-drift DEG_PER_M. Unset: a perfect odometry in the world frame.
// Help lines of those options, their text starting at `column`.
std::string OdometryUsage(size_t column);
extern const std::vector<std::string> kOdometryOptions;
sim::OdometryOptions ParseOdometryOptions(const ParsedArgs& args);
// "start 2% 1deg/m" for summaries; "" for a perfect odometry in the world frame.
std::string DescribeOdometry(const sim::OdometryOptions& odometry);

}  // namespace tools
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TOOLS_EVALUATE_WORLD_H_
