#ifndef BAYES_IMITATION_EXPERIMENTS_SEEDS_H_
#define BAYES_IMITATION_EXPERIMENTS_SEEDS_H_

#include <cstdint>

namespace bayes_imitation {
namespace experiments {

// Independent seeds for the parts of an experiment (episode k, trial k) from
// one user seed: splitmix64 of the pair, so neighbouring seeds do not share
// random streams.
inline uint64_t MixSeed(uint64_t seed, uint64_t index) {
  uint64_t z = seed * 0x9E3779B97F4A7C15ULL + index + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_SEEDS_H_
