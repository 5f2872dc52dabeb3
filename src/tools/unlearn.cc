// unlearn: removes what one teaching session (or one segment of it) taught.
#include <algorithm>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/provenance.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

const ToolSpec kSpec{
    "unlearn",
    "Usage: unlearn MODEL --session ID -o NEW\n"
    "       unlearn MODEL --log LOG -o NEW     (a model without provenance)\n"
    "\n"
    "Un-teaches one demonstration: removes exactly what session ID (e.g. 3) or\n"
    "segment ID (e.g. 3.2, one operator takeover) taught, and writes NEW. The\n"
    "cells it touched become the merge of their remaining contributions, so\n"
    "NEW is the model learn would have built without it. Find the ID with\n"
    "`explain MODEL --cell C`, `explain MODEL` (lists the sessions) or\n"
    "`inspect MODEL --conflicts` (names the odd one out). A removed ID is\n"
    "not given to a later session (learn --add gets a new one). What a model\n"
    "learned beside the CPT (the place models' map, feature_model.learned) is\n"
    "kept as it was, and unlearn says so: the map still holds the removed\n"
    "session's part; learn the remaining logs again to drop it there too.\n"
    "\n"
    "  --session ID     session (3) or segment (3.2) to remove\n"
    "  --log LOG        for a model without provenance (format 1): learn LOG\n"
    "                   and subtract it with the inverse of the merge formula;\n"
    "                   LOG must be one of the model's inputs, unchanged\n"
    "  -o NEW           model file to write (may be MODEL; atomic)\n"
    "  -h, --help       this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad model or an ID that names nothing,\n"
    "2 on a wrong command line.\n",
    {"--session", "--log", "-o"},
    {},
    1,
    1,
    "MODEL"};

// Without provenance: learn the log alone and remove it with Unmerge.
// Returns what was removed, for the summary printed once NEW is written.
std::string UnlearnLog(const std::string& path, Model* loaded, const std::string& log) {
  Model& model = *loaded;
  if (model.has_provenance) {
    throw UsageError(path + " has provenance: use --session ID (see `explain " + path + "`)");
  }
  if (!model.features().LearnedText().empty()) {
    // Its cells were computed against the map as it grew: learning the log
    // again against the finished map would give other cells.
    throw std::runtime_error(path + ": its feature model '" + model.feature_model_name() +
                             "' learned a map beside the CPT, so the cells " + log +
                             " taught cannot be recomputed; learn the remaining logs again instead");
  }
  const auto it = std::find_if(model.inputs.begin(), model.inputs.end(),
                               [&](const ModelInput& in) { return in.path == log; });
  if (it == model.inputs.end()) {
    throw std::runtime_error(log + " is not among the inputs of " + path +
                             " (see `inspect " + path + "`); give the path as it was learned");
  }
  ScanLogReader reader(log);
  Model part(model.shared_features());
  const ModelInput input = LearnSession(&reader, &part);
  if (input.records != it->records) {
    throw std::runtime_error(log + " has " + std::to_string(input.records) + " records, but " +
                             path + " learned " + std::to_string(it->records) +
                             " from it: the file changed since");
  }
  try {
    model.table.Unmerge(part.table);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(log + " was not learned into " + path + ": " + e.what());
  }
  model.inputs.erase(it);
  return "unlearn: removed " + log + ": " + std::to_string(input.records) + " records, " +
         std::to_string(input.records - input.skipped_no_cell) + " samples\n";
}

int Unlearn(const ParsedArgs& args) {
  const std::string& path = args.positional[0];
  const std::optional<std::string> output = args.Value("-o");
  const std::optional<std::string> session = args.Value("--session");
  const std::optional<std::string> log = args.Value("--log");
  if (!output) throw UsageError("missing -o NEW");
  if (session.has_value() == log.has_value()) throw UsageError("give one of --session ID, --log LOG");
  Model model = LoadModel(path);
  std::ostringstream summary;
  if (log) {
    summary << UnlearnLog(path, &model, *log);
  } else {
    ContributionId id;
    try {
      id = ParseContributionId(*session);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--session: ") + e.what());
    }
    if (!model.has_provenance) {
      throw std::runtime_error(path +
                               ": this model has no provenance (format version 1): it does not "
                               "know its sessions; use --log LOG, or re-learn it from its logs");
    }
    std::string what = "session " + ToString(id);
    if (const ModelInput* input = FindSession(model, id.session)) what += " (" + input->path + ")";
    Removal removal;
    try {
      removal = RemoveContribution(&model, id);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    summary << "unlearn: removed " << what << ": " << removal.records << " records, "
            << removal.samples << " samples from " << removal.cells.size() << " cell(s)";
    if (removal.cells_emptied > 0) summary << ", " << removal.cells_emptied << " now unseen";
    summary << "\n";
  }
  if (!model.features().LearnedText().empty()) {
    summary << "unlearn: kept what " << model.feature_model_name()
            << " learned beside the CPT (feature_model.learned, its map) as it was: it still holds the removed "
               "part; to drop it there too, learn the remaining logs again\n";
  }
  SaveModel(*output, model);  // nothing is reported as removed unless NEW is written
  std::cout << summary.str() << "unlearn: wrote " << *output << ", " << model.table.SeenCells() << " of "
            << model.table.CellCount() << " cells seen\n";
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

BAYES_IMITATION_TOOL_MAIN(kSpec, Unlearn)
