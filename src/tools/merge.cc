// merge: combines models learned separately, exactly (Chan et al.).
#include <iostream>
#include <stdexcept>
#include <string>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/provenance.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

const ToolSpec kSpec{
    "merge",
    "Usage: merge MODEL... -o MODEL\n"
    "\n"
    "Merges model files of the same feature model into one, cell by cell, with\n"
    "the exact parallel formula for count, mean and M2: the result is the model\n"
    "learn would build from all their logs together. The inputs of all models\n"
    "are kept; their teaching sessions too when every model has provenance\n"
    "(later models' sessions are renumbered after the earlier ones'). The\n"
    "output is written atomically and may be one of the inputs. Models that\n"
    "learned a map beside the CPT (place, config_place, place_side) merge only\n"
    "when their maps are the same: a cell names a place of its own map.\n"
    "\n"
    "  -o MODEL     model file to write (required)\n"
    "  -h, --help   this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad model file, 2 on a wrong command line.\n",
    {"-o"},
    {},
    1,
    static_cast<size_t>(-1),
    "MODEL"};

int Merge(const ParsedArgs& args) {
  const std::optional<std::string> output = args.Value("-o");
  if (!output) throw UsageError("missing -o MODEL");
  Model merged = LoadModel(args.positional[0]);
  bool provenance_note_pending = true;
  for (size_t i = 1; i < args.positional.size(); ++i) {
    const std::string& path = args.positional[i];
    const Model next = LoadModel(path);
    if (next.feature_model_name() != merged.feature_model_name()) {
      throw std::runtime_error(path + ": feature model '" + next.feature_model_name() +
                               "' differs from '" + merged.feature_model_name() + "' of " +
                               args.positional[0] + "; only models of one feature model merge");
    }
    const bool had_provenance = merged.has_provenance && next.has_provenance;
    int offset = 0;
    try {
      offset = MergeModelInto(&merged, next);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + " and " + args.positional[0] + " do not merge: " + e.what());
    }
    if (had_provenance && offset > 0) {
      std::cout << "merge: sessions of " << path << " renumbered +" << offset << "\n";
    }
    if (!merged.has_provenance && provenance_note_pending) {
      std::cerr << "merge: note: " << (next.has_provenance ? args.positional[0] : path)
                << " has no provenance, so the merged model has none (explain and unlearn "
                   "need it; learn --add keeps it)\n";
      provenance_note_pending = false;
    }
  }
  SaveModel(*output, merged);
  std::cout << "merge: wrote " << *output << " from " << args.positional.size() << " model(s), "
            << merged.table.SeenCells() << " of " << merged.table.CellCount()
            << " cells seen\n";
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

BAYES_IMITATION_TOOL_MAIN(kSpec, Merge)
