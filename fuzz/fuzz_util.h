// Helpers shared by the libFuzzer targets of fuzz/.
#ifndef BAYES_IMITATION_FUZZ_FUZZ_UTIL_H_
#define BAYES_IMITATION_FUZZ_FUZZ_UTIL_H_

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace bayes_imitation {
namespace fuzz {

// The readers under test take paths, as the tools do: each input is written
// to one file per process (in $TMPDIR, on the same disk as the corpus).
inline std::string WriteInput(const std::string& name, const uint8_t* data, size_t size) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path =
      std::string(tmp && *tmp ? tmp : "/tmp") + "/bayes_imitation_fuzz_" + std::to_string(::getpid()) + "_" + name;
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  std::fclose(file);
  return path;
}

// A property the code promises did not hold: a crash for libFuzzer.
[[noreturn]] inline void Broken(const std::string& what) {
  std::fprintf(stderr, "fuzz property broken: %s\n", what.c_str());
  std::abort();
}

}  // namespace fuzz
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_FUZZ_FUZZ_UTIL_H_
