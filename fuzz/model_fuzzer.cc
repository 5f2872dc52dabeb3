// The model loader on any bytes. For anything that loads: merge it with
// itself, un-teach its first session, explain every seen cell, and save and
// load it again; each must work (or give a clear error, for merge and
// unlearn at their limits), and the reload must equal what was saved.
#include <cstdint>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/provenance.h"
#include "fuzz_util.h"

using namespace bayes_imitation;

namespace {

void SaveAndReload(const std::string& path, const Model& model, const char* what) {
  Model reloaded(model.shared_features());
  try {
    SaveModel(path, model);
    reloaded = LoadModel(path);
  } catch (const std::exception& e) {
    fuzz::Broken(std::string(what) + ": does not save and load again: " + e.what());
  }
  for (int c = 0; c < model.table.CellCount(); ++c) {
    if (reloaded.table.At(c).translation_mm_s.n() != model.table.At(c).translation_mm_s.n()) {
      fuzz::Broken(std::string(what) + ": cell " + std::to_string(c) + " changed its n on reload");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::WriteInput("in.model", data, size);
  static const std::string out = path + ".out";
  std::optional<Model> loaded;
  try {
    loaded = LoadModel(path);
  } catch (const ModelFileError&) {
    return 0;
  }
  Model& model = *loaded;
  const FeatureModelInterface* feature_model = &model.features();
  SaveAndReload(out, model, "loaded model");
  for (int c = 0; c < model.table.CellCount(); ++c) {
    if (model.table.At(c).translation_mm_s.n() == 0) continue;
    ExplainCell(model, *feature_model, c);
    TaughtBySummary(model, c);
  }
  {
    Model merged = model;
    bool ok = true;
    try {
      MergeModelInto(&merged, model);
    } catch (const std::invalid_argument&) {
      ok = false;  // the session-id limit
    } catch (const std::overflow_error&) {
      ok = false;
    }
    bool saved = false;
    if (ok) {
      try {
        SaveModel(out, merged);
        saved = true;
      } catch (const ModelFileError&) {
        // The sum may pass the loader's bounds: refused before the write.
      }
    }
    if (saved) {
      try {
        LoadModel(out);
      } catch (const std::exception& e) {
        fuzz::Broken(std::string("merge wrote a model that does not load: ") + e.what());
      }
    }
  }
  if (model.has_provenance && !model.inputs.empty()) {
    Model unlearned = model;
    ContributionId id;
    id.session = model.inputs.front().session;
    try {
      RemoveContribution(&unlearned, id);
    } catch (const std::invalid_argument&) {
      return 0;  // session 0 cannot be removed on its own
    }
    SaveAndReload(out, unlearned, "model after unlearn");
  }
  return 0;
}
