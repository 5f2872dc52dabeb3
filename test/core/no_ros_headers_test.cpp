// The core, HAL, simulator and URG driver must build without ROS: no file
// under include/bayes_imitation/{core,hal,sim,urg} or src/{core,hal,sim,urg}
// may include a ROS header.
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#ifndef BAYES_IMITATION_SOURCE_DIR
#error "BAYES_IMITATION_SOURCE_DIR must be defined by the build"
#endif

namespace {

namespace fs = std::filesystem;

// #include <ros/...>, "sensor_msgs/...", <tf2...>, <rosbag/...>, any *_msgs or
// *_srvs package, <roscpp...>, <actionlib...>, <message_filters/...>.
const std::regex& RosInclude() {
  static const std::regex pattern(
      R"(^\s*#\s*include\s*[<"]\s*(ros/|ros\.h|roscpp|rosbag/|rosconsole|tf2|tf/|[A-Za-z0-9_]*_msgs/|[A-Za-z0-9_]*_srvs/|actionlib|message_filters/|nodelet/|pluginlib/|image_transport/|dynamic_reconfigure/|xmlrpcpp|urdf/))");
  return pattern;
}

std::vector<std::string> RosIncludesIn(const fs::path& file) {
  std::vector<std::string> found;
  std::ifstream in(file);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (std::regex_search(line, RosInclude())) {
      found.push_back(file.string() + ":" + std::to_string(number) + ": " + line);
    }
  }
  return found;
}

TEST(NoRosHeadersTest, PatternCatchesRosIncludes) {
  for (const char* line : {"#include <ros/ros.h>", "#include <sensor_msgs/LaserScan.h>",
                           "  #  include \"tf2_ros/buffer.h\"", "#include <tf2/LinearMath/Quaternion.h>",
                           "#include <geometry_msgs/Twist.h>", "#include <rosbag/bag.h>",
                           "#include <std_srvs/Empty.h>"}) {
    EXPECT_TRUE(std::regex_search(std::string(line), RosInclude())) << line;
  }
  for (const char* line : {"#include <vector>", "#include \"bayes_imitation/core/features/scan.h\"",
                           "#include <yaml-cpp/yaml.h>", "#include <box2d/box2d.h>",
                           "// see <ros/ros.h>", "#include <urdf_model/model.h>",
                           "#include <urdf_parser/urdf_parser.h>"}) {
    EXPECT_FALSE(std::regex_search(std::string(line), RosInclude())) << line;
  }
}

TEST(NoRosHeadersTest, CoreHalSimUrgIncludeNoRosHeader) {
  const fs::path root(BAYES_IMITATION_SOURCE_DIR);
  ASSERT_TRUE(fs::exists(root / "include/bayes_imitation/core/features/scan.h")) << root;
  std::vector<std::string> offending;
  int files = 0;
  for (const char* dir : {"include/bayes_imitation/core", "include/bayes_imitation/hal",
                          "include/bayes_imitation/sim", "include/bayes_imitation/urg", "src/core",
                          "src/hal", "src/sim", "src/urg"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      if (!entry.is_regular_file()) continue;
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".hpp" && ext != ".cc" && ext != ".cpp" && ext != ".c") continue;
      ++files;
      for (const std::string& hit : RosIncludesIn(entry.path())) offending.push_back(hit);
    }
  }
  EXPECT_GT(files, 10);  // the scan really looked at the sources
  for (const std::string& hit : offending) ADD_FAILURE() << "ROS header outside src/ros: " << hit;
}

}  // namespace
