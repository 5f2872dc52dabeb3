#include "bayes_imitation/sim/velocity_script.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace sim {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(VelocityScriptTest, HoldsEachCommandUntilTheNext) {
  const VelocityScript script = VelocityScript::Load(
      WriteTemp("ok.txt", "# t v w\n0.5 300 0\n\n2.0 200 -15  # turn right\n4 0 0\n"));
  ASSERT_EQ(script.entries().size(), 3u);
  EXPECT_EQ(script.At(0.0).trans_mm_s, 0);  // before the first entry
  EXPECT_EQ(script.At(0.5).trans_mm_s, 300);
  EXPECT_EQ(script.At(1.99).trans_mm_s, 300);
  EXPECT_EQ(script.At(2.0).rot_deg_s, -15);
  EXPECT_EQ(script.At(100).trans_mm_s, 0);
}

void ExpectError(const std::string& text, const std::string& expected) {
  const std::string path = WriteTemp("bad.txt", text);
  try {
    VelocityScript::Load(path);
    FAIL() << "expected VelocityScriptError for: " << text;
  } catch (const VelocityScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(path + expected), std::string::npos) << e.what();
  }
}

TEST(VelocityScriptTest, ErrorsNameFileLineAndField) {
  ExpectError("0 100 0\n1 fast 0\n", ":2: trans_mm_s: expected a number");
  ExpectError("0 100\n", ":1: rot_deg_s: expected a number");
  ExpectError("1 100 0\n0.5 0 0\n", ":2: time_s: times must increase");
  ExpectError("0 1 2 3\n", ":1: (line): unexpected '3'");
  ExpectError("# nothing\n", ":1: (file): no entries");
  EXPECT_THROW(VelocityScript::Load("/nonexistent/script.txt"), VelocityScriptError);
}

}  // namespace
}  // namespace sim
}  // namespace bayes_imitation
