// The scan-log reader on any bytes: every record it returns is learned, and
// the model learned from them must save and load again (nothing a log lets
// through may give a model the loader refuses).
#include <cstdint>
#include <exception>
#include <memory>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "fuzz_util.h"

using namespace bayes_imitation;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string log = fuzz::WriteInput("scan.log", data, size);
  static const std::string model_path = log + ".model";
  bool strict_ok = false;
  for (const bool skip : {false, true}) {
    // Skipping gives the same records when nothing was bad: run it only
    // after a strict read failed.
    if (skip && strict_ok) break;
    ScanLogReaderOptions options;
    options.skip_bad_records = skip;
    // config: a sparse model file (only the seen cells): cheaper to save and
    // load than paper's 180 dense cells under ASan.
    Model model = Model::Named("config");
    model.has_provenance = true;
    try {
      ScanLogReader reader(log, options);
      LearnSession(&reader, &model, SegmentOptions(), {});
    } catch (const std::exception&) {
      continue;  // a clear error is a fine answer to a bad log
    }
    if (!skip) strict_ok = true;
    try {
      SaveModel(model_path, model);
      LoadModel(model_path);
    } catch (const std::exception& e) {
      fuzz::Broken(std::string("a model learned from a readable log does not save and load: ") + e.what());
    }
  }
  return 0;
}
