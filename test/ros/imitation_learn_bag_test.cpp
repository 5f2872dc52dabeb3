// `learn --bag`: the real learn tool on a bag written here learns each scan
// with the latest odometry before it (expected cells and means by hand).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

#include "bayes_imitation/core/io/model_file.h"

namespace bayes_imitation {
namespace {

sensor_msgs::LaserScan Scan(double t, bool obstacle_ahead) {
  sensor_msgs::LaserScan scan;
  scan.header.stamp = ros::Time(t);
  scan.angle_min = static_cast<float>(-80.0 * M_PI / 180.0);
  scan.angle_increment = static_cast<float>(M_PI / 180.0);
  scan.ranges.assign(161, 3.995f);
  if (obstacle_ahead) scan.ranges[80] = 0.25f;  // cell 75; otherwise cell 150
  return scan;
}

nav_msgs::Odometry Odom(double v_m_s) {
  nav_msgs::Odometry odom;
  odom.pose.pose.orientation.w = 1.0;
  odom.twist.twist.linear.x = v_m_s;
  return odom;
}

TEST(LearnBagTest, LearnsEachScanWithTheLatestOdometry) {
  ros::Time::init();
  const std::string base = "/tmp/bayes_imitation_learn_bag_" + std::to_string(getpid());
  const std::string bag_path = base + ".bag", model_path = base + ".model";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    bag.write("/odom", ros::Time(1.0), Odom(0.2));
    bag.write("/base_scan", ros::Time(1.1), Scan(1.1, false));
    bag.write("/base_scan", ros::Time(1.2), Scan(1.2, false));
    bag.write("/odom", ros::Time(1.25), Odom(0.4));
    bag.write("/base_scan", ros::Time(1.3), Scan(1.3, false));
    bag.write("/odom", ros::Time(1.35), Odom(-0.05));
    bag.write("/base_scan", ros::Time(1.4), Scan(1.4, true));
  }
  const std::string command = std::string(LEARN_PATH) + " --bag " + bag_path +
                              " --scan-topic base_scan --vel-topic /odom --feature-model paper -o " + model_path +
                              " > " + base + ".out 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const Model model = LoadModel(model_path);
  EXPECT_EQ(model.table.SeenCells(), 2);
  // Cell 150: 200, 200, 400 mm/s -> mean 266.67, M2 = 2 * 66.67^2 + 133.33^2.
  EXPECT_EQ(model.table.At(150).translation_mm_s.n(), 3);
  EXPECT_NEAR(model.table.At(150).translation_mm_s.mean(), 800.0 / 3.0, 1e-9);
  EXPECT_NEAR(model.table.At(150).translation_mm_s.m2(), 80000.0 / 3.0, 1e-6);
  EXPECT_EQ(model.table.At(75).translation_mm_s.n(), 1);
  EXPECT_NEAR(model.table.At(75).translation_mm_s.mean(), -50.0, 1e-9);
  ASSERT_EQ(model.inputs.size(), 1u);
  EXPECT_EQ(model.inputs[0].path, bag_path);
  EXPECT_EQ(model.inputs[0].records, 4);
  for (const std::string& p : {bag_path, model_path, base + ".out"}) std::remove(p.c_str());
}

TEST(LearnBagTest, AMissingBagIsAnErrorNamingIt) {
  const std::string missing = "/tmp/bayes_imitation_no_such_" + std::to_string(getpid()) + ".bag";
  const std::string out = missing + ".out";
  const std::string command = std::string(LEARN_PATH) + " --bag " + missing + " -o " + missing +
                              ".model > " + out + " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
  FILE* f = std::fopen(out.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char text[512] = {};
  const size_t n = std::fread(text, 1, sizeof(text) - 1, f);
  std::fclose(f);
  EXPECT_NE(std::string(text, n).find(missing), std::string::npos) << text;
  std::remove(out.c_str());
}

}  // namespace
}  // namespace bayes_imitation
