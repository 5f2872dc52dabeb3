#include "tool_common.h"

#include <sys/stat.h>

#include <cstdio>
#include <exception>
#include <iostream>

#include "bayes_imitation/core/features/cone_view.h"
#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {
namespace tools {

std::optional<std::string> ParsedArgs::Value(const std::string& option) const {
  const auto it = values.find(option);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::string ParsedArgs::ValueOr(const std::string& option, const std::string& fallback) const {
  return Value(option).value_or(fallback);
}

ParsedArgs ParseArgs(const ToolSpec& spec, int argc, char** argv) {
  ParsedArgs args;
  bool options_done = false;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (options_done || arg.size() < 2 || arg[0] != '-') {
      args.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    std::optional<std::string> inline_value;
    const size_t eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    if (spec.flag_options.count(arg)) {
      if (inline_value) throw UsageError("option " + arg + " takes no value");
      args.flags.insert(arg);
    } else if (spec.value_options.count(arg)) {
      if (args.values.count(arg)) throw UsageError("option " + arg + " given twice");
      if (inline_value) {
        args.values[arg] = *inline_value;
      } else {
        if (i + 1 >= argc) throw UsageError("option " + arg + " needs a value");
        args.values[arg] = argv[++i];
      }
    } else {
      throw UsageError("unknown option " + arg);
    }
  }
  if (args.positional.size() < spec.min_positional) {
    throw UsageError("missing " + spec.positional_name);
  }
  if (args.positional.size() > spec.max_positional) {
    throw UsageError("too many arguments (unexpected '" + args.positional[spec.max_positional] + "')");
  }
  return args;
}

int RunTool(const ToolSpec& spec, int argc, char** argv,
            const std::function<int(const ParsedArgs&)>& body) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg == "-h" || arg == "--help") {
      std::cout << spec.usage;
      return 0;
    }
  }
  try {
    const int status = body(ParseArgs(spec, argc, argv));
    // A tool's output is its result: a full disk or a closed pipe must not
    // look like success.
    std::cout.flush();
    if (status == 0 && !std::cout) {
      std::cerr << spec.name << ": error: cannot write to standard output\n";
      return 1;
    }
    return status;
  } catch (const UsageError& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n"
              << "Try '" << spec.name << " --help'.\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    return 1;
  }
}

std::shared_ptr<const FeatureModelInterface> FeatureModelByName(const std::string& name) {
  try {
    return CreateFeatureModel(name);
  } catch (const UnknownFeatureModelError& e) {
    throw UsageError(e.what());
  }
}

namespace {

// A model's help line and what its interface says about it, so the lines
// need no upkeep: "...; needs odometry; backs off to paper" (a chain of
// back-off levels: "backs off to A, then B").
std::string HelpLine(const FeatureModelRegistration& r) {
  const std::shared_ptr<const FeatureModelInterface> model = r.create();
  std::string line = r.help;
  if (model->NeedsOdometry()) line += "; needs odometry";
  if (model->Coarse()) {
    line += "; backs off to " + model->Coarse()->Name();
    for (auto level = model->Coarse()->Coarse(); level; level = level->Coarse()) line += ", then " + level->Name();
  }
  return line;
}

}  // namespace

std::string FeatureModelChoices(int indent) {
  std::string text;
  for (const FeatureModelRegistration* r : FeatureModelRegistry::Instance().All()) {
    text += std::string(static_cast<size_t>(indent), ' ') + r->name;
    for (const std::string& alias : r->aliases) text += " (alias " + alias + ")";
    text += ": " + HelpLine(*r) + "\n";
  }
  return text;
}

void PrintFeatureModels(std::ostream& out) {
  for (const FeatureModelRegistration* r : FeatureModelRegistry::Instance().All()) {
    out << r->name << "  " << HelpLine(*r) << "\n";
  }
}

int PaperDistanceOf(const FeatureModelInterface& model, std::optional<int> cell) {
  const ConeViewInterface* cones = model.ConeView();
  if (!cell || !cones) return -1;
  return cones->DistanceOfCell(*cell);
}

int PaperAngleOf(const FeatureModelInterface& model, std::optional<int> cell) {
  const ConeViewInterface* cones = model.ConeView();
  if (!cell || !cones) return -1;
  return cones->AngleOfCell(*cell);
}

std::string CsvField(const std::string& text, bool always) {
  if (!always && text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string FormatNumber(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.12g", value);
  return buffer;
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

}  // namespace tools
}  // namespace bayes_imitation
