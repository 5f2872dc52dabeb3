#include "tool_common.h"

#include <sys/stat.h>

#include <cstdio>
#include <exception>
#include <iostream>

#include "bayes_imitation/core/features/paper_feature_model.h"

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
  std::shared_ptr<const FeatureModelInterface> model = CreateFeatureModel(name);
  if (!model) throw UsageError("unknown feature model '" + name + "' (known: " +
                               KnownFeatureModelNames() + ")");
  return model;
}

LoadedModel LoadModelFile(const std::string& path) {
  LoadedModel loaded{LoadModel(path), nullptr};
  // LoadModel validated the name, so the factory knows it.
  loaded.feature_model = CreateFeatureModel(loaded.model.feature_model);
  return loaded;
}

int PaperDistanceOf(const FeatureModelInterface& model, std::optional<int> cell) {
  if (!cell || !dynamic_cast<const PaperFeatureModel*>(&model)) return -1;
  return *cell / PaperFeatureModel::kAngles + 1;
}

int PaperAngleOf(const FeatureModelInterface& model, std::optional<int> cell) {
  if (!cell || !dynamic_cast<const PaperFeatureModel*>(&model)) return -1;
  return *cell % PaperFeatureModel::kAngles;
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
