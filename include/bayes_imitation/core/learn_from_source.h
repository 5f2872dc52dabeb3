#ifndef BAYES_IMITATION_CORE_LEARN_FROM_SOURCE_H_
#define BAYES_IMITATION_CORE_LEARN_FROM_SOURCE_H_

#include <cstdint>
#include <functional>

#include "bayes_imitation/core/learner.h"
#include "bayes_imitation/core/model_file.h"
#include "bayes_imitation/core/record_source.h"

namespace bayes_imitation {

// Called every kLearnProgressEvery records with the source being read.
using LearnProgress = std::function<void(const RecordSourceInterface& source)>;
constexpr int64_t kLearnProgressEvery = 1024;

// Feeds every record of `source` to `learner` and returns the input's
// provenance for the model file (path, bytes, records, skipped counts).
// Exceptions of the source (bad records when not skipping) propagate.
ModelInput LearnFromSource(RecordSourceInterface* source, Learner* learner,
                           const LearnProgress& progress = {});

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARN_FROM_SOURCE_H_
