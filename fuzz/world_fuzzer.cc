// The world loader on any bytes: whatever loads must build a Box2D world
// and step it (Box2D aborts on shapes it cannot hold: the loader must refuse
// them first). The world file sits in TMP/worlds/ beside copies of the
// repository's robots/ and urdf/, so `robot: ../robots/p3dx.yaml` resolves.
#include <sys/stat.h>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>

#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/world.h"
#include "fuzz_util.h"

using namespace bayes_imitation;

namespace {
std::string g_world_path;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path root =
      std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("bayes_imitation_fuzz_world_" + std::to_string(::getpid()));
  std::filesystem::create_directories(root / "worlds");
  for (const char* folder : {"robots", "urdf"}) {
    std::filesystem::copy(std::filesystem::path(BAYES_IMITATION_SOURCE_DIR) / folder, root / folder,
                          std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  }
  g_world_path = (root / "worlds" / "fuzz.yaml").string();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FILE* file = std::fopen(g_world_path.c_str(), "wb");
  if (!file) std::abort();
  if (size > 0) std::fwrite(data, 1, size, file);
  std::fclose(file);
  sim::WorldSpec world;
  try {
    world = sim::LoadWorld(g_world_path);
  } catch (const sim::WorldError&) {
    return 0;
  }
  try {
    sim::Simulator simulator(world, sim::SimOptions());
    simulator.SetVel(400.0);
    simulator.SetRotVel(30.0);
    for (int i = 0; i < 60; ++i) simulator.Step();
    for (const auto& region : world.start_regions) {
      std::mt19937_64 rng(1);
      (void)simulator.SampleStartPose(region, &rng);
    }
  } catch (const sim::WorldError&) {
    // The start pose overlaps an obstacle: a clear error.
  }
  return 0;
}
