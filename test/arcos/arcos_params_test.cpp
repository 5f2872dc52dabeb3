// The ARCOS block of a robot file is read like the rest of it (issue 15):
// no duplicate key, no alias, a directory named.
#include "bayes_imitation/arcos/arcos_params.h"

#include <string>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace arcos {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

std::string LoadError(const std::string& path) {
  try {
    LoadArcosParams(path);
  } catch (const ArcosParamsError& e) {
    return e.what();
  }
  return "";
}

TEST(ArcosParamsTest, RobotFileLoads) { EXPECT_NO_THROW(LoadArcosParams(kSource + "/robots/p3dx.yaml")); }

TEST(ArcosParamsTest, DuplicateKeysAndDirectoriesAreNamed) {
  const std::string duplicate = kSource + "/test/sim/invalid_robots/duplicate_key.yaml";
  EXPECT_EQ(LoadError(duplicate).rfind(duplicate + ":7: (yaml): duplicate key 'max_rot_deg_s'", 0), 0u)
      << LoadError(duplicate);
  const std::string folder = kSource + "/robots";
  EXPECT_EQ(LoadError(folder), folder + ":0: (file): is a directory, not a file");
}

}  // namespace
}  // namespace arcos
}  // namespace bayes_imitation
