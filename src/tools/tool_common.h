#ifndef BAYES_IMITATION_TOOLS_TOOL_COMMON_H_
#define BAYES_IMITATION_TOOLS_TOOL_COMMON_H_

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/io/model_file.h"

namespace bayes_imitation {
namespace tools {

// What a tool accepts on its command line, and its --help text.
struct ToolSpec {
  std::string name;                       // e.g. "learn"
  std::string usage;                      // printed by --help
  std::set<std::string> value_options;    // options followed by a value, e.g. "-o"
  std::set<std::string> flag_options;     // options without a value, e.g. "--csv"
  size_t min_positional = 0;
  size_t max_positional = static_cast<size_t>(-1);
  std::string positional_name = "argument";  // for "missing LOG"
};

// A command line after parsing: positional arguments in order, options.
struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  std::set<std::string> flags;

  bool Has(const std::string& flag) const { return flags.count(flag) > 0; }
  std::optional<std::string> Value(const std::string& option) const;
  std::string ValueOr(const std::string& option, const std::string& fallback) const;
};

// A wrong command line; the tool prints it with a pointer to --help, exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses argv[1..]: "--opt value", "--opt=value", flags, "--" ends options.
// Throws UsageError for an unknown option, a missing value, an option given
// twice or a wrong number of positional arguments. -h / --help is handled by
// RunTool before this is called.
ParsedArgs ParseArgs(const ToolSpec& spec, int argc, char** argv);

// Runs a tool's body: prints --help (exit 0), a UsageError (exit 2), or any
// other error (exit 1) as "TOOL: error: MESSAGE" on stderr. Model and log
// errors already read "FILE:LINE: FIELD: message".
int RunTool(const ToolSpec& spec, int argc, char** argv,
            const std::function<int(const ParsedArgs&)>& body);

// A tool's main(): RunTool with its spec and body (named as in its own
// namespace), so every tool ends the same way in one line.
#define BAYES_IMITATION_TOOL_MAIN(spec, body)                     \
  int main(int argc, char** argv) {                               \
    using namespace ::bayes_imitation::tools;                     \
    return RunTool(spec, argc, argv, body);                       \
  }

// The registered feature model of that name or alias; throws UsageError
// listing the registered names.
std::shared_ptr<const FeatureModelInterface> FeatureModelByName(const std::string& name);

// For --help texts: the registered models, one a line ("name: help"), each
// line indented by `indent` spaces and ending in a newline.
std::string FeatureModelChoices(int indent);
// learn --list-models: one registered model a line, its name then its help.
void PrintFeatureModels(std::ostream& out);

// Distance and Angle of a cell of a model with the paper's cone grid
// (FeatureModelInterface::ConeView()); -1 for other models or no cell.
int PaperDistanceOf(const FeatureModelInterface& model, std::optional<int> cell);
int PaperAngleOf(const FeatureModelInterface& model, std::optional<int> cell);

// Whether both paths name one existing file (same device and inode: also
// through a link or another spelling of the path).
bool SameFile(const std::string& a, const std::string& b);

// "%.12g": at least the 9 significant digits the CSV outputs promise.
std::string FormatNumber(double value);

// One CSV field as RFC 4180 has it: in double quotes (inner quotes doubled)
// when it holds a comma, a quote or a line break, or when `always`; else as
// it is. A label or path with a comma must not shift the columns.
std::string CsvField(const std::string& text, bool always = false);

}  // namespace tools
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TOOLS_TOOL_COMMON_H_
