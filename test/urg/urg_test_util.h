#ifndef BAYES_IMITATION_TEST_URG_URG_TEST_UTIL_H_
#define BAYES_IMITATION_TEST_URG_URG_TEST_UTIL_H_

#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <thread>

namespace bayes_imitation {
namespace urg {

// Polls `condition` until it holds or `timeout_s` passes (generous timeouts:
// the test machine is loaded; this never asserts speed).
inline bool WaitUntil(const std::function<bool()>& condition, double timeout_s = 30.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

// A fresh directory under /tmp, removed with its contents at destruction.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/urg_test_XXXXXX";
    path_ = ::mkdtemp(pattern);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The emulator's room computed independently of it: walls 2000 mm ahead,
// 800 mm behind, 1500 mm left, 1200 mm right; `step` of a URG-04LX
// (1024 steps per turn, front 384).
inline double RoomRangeMm(int step) {
  const double a = (step - 384) * 2.0 * 3.14159265358979323846 / 1024.0;
  double best = 1e9;
  if (std::cos(a) > 1e-9) best = std::fmin(best, 2000.0 / std::cos(a));
  if (std::cos(a) < -1e-9) best = std::fmin(best, -800.0 / std::cos(a));
  if (std::sin(a) > 1e-9) best = std::fmin(best, 1500.0 / std::sin(a));
  if (std::sin(a) < -1e-9) best = std::fmin(best, -1200.0 / std::sin(a));
  return best;
}

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_URG_URG_TEST_UTIL_H_
