#ifndef BAYES_IMITATION_TEST_ARCOS_ARCOS_TEST_UTIL_H_
#define BAYES_IMITATION_TEST_ARCOS_ARCOS_TEST_UTIL_H_

#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "bayes_imitation/arcos/arcos_emulator.h"
#include "bayes_imitation/arcos/arcos_params.h"
#include "bayes_imitation/arcos/robot_world.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace arcos {

// Polls `condition` until it holds or `timeout_s` passes (generous: the test
// machine is loaded; nothing here asserts speed).
inline bool WaitUntil(const std::function<bool()>& condition, double timeout_s = 20.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

inline std::string SourcePath(const std::string& relative) {
  return std::string(BAYES_IMITATION_SOURCE_DIR) + "/" + relative;
}

// The P3-DX of worlds/box.yaml (4 x 3 m, robot at the centre facing +x) on a
// pseudo-terminal behind a symlink in a fresh folder.
class EmulatedRobot {
 public:
  explicit EmulatedRobot(std::function<void(ArcosEmulatorOptions*)> tweak = {}) {
    char pattern[] = "/tmp/arcos_test_XXXXXX";
    dir_ = ::mkdtemp(pattern);
    const sim::WorldSpec spec = sim::LoadWorld(SourcePath("worlds/box.yaml"));
    options_.robot = spec.robot;
    options_.params = LoadArcosParams(spec.robot.file);
    options_.link_path = dir_ + "/p3dx";
    if (tweak) tweak(&options_);
    world_ = std::make_unique<RobotWorld>(spec, "", options_.params.sonars);
    world_->Start();
    emulator_ = std::make_unique<ArcosEmulator>(options_, world_.get());
    std::string error;
    if (!emulator_->Start(&error)) throw std::runtime_error(error);
  }
  ~EmulatedRobot() {
    emulator_.reset();
    world_.reset();
    std::system(("rm -rf '" + dir_ + "'").c_str());
  }
  ArcosEmulator& emulator() { return *emulator_; }
  RobotWorld& world() { return *world_; }
  const ArcosParams& params() const { return options_.params; }
  const ArcosEmulatorOptions& options() const { return options_; }
  std::string link() const { return options_.link_path; }

 private:
  std::string dir_;
  ArcosEmulatorOptions options_;
  std::unique_ptr<RobotWorld> world_;
  std::unique_ptr<ArcosEmulator> emulator_;
};

}  // namespace arcos
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_ARCOS_ARCOS_TEST_UTIL_H_
