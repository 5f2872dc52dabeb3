#ifndef BAYES_IMITATION_TEST_ROS_ROSTEST_MAIN_H_
#define BAYES_IMITATION_TEST_ROS_ROSTEST_MAIN_H_

// The main() the package's rostests share (one copy instead of one a test).
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>

namespace bayes_imitation {
namespace testing {

// gtest's flags, ros::init as `name`, a node handle held for the run (the
// test stays registered with the master), an AsyncSpinner of
// `spinner_threads` for the subscriptions' callbacks (0: the tests spin
// themselves), the tests, then `after` (e.g. RemoveTempFiles).
inline int RunRostest(int argc, char** argv, const std::string& name, int spinner_threads = 1,
                      const std::function<void()>& after = {}) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, name);
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(spinner_threads > 0 ? spinner_threads : 1);
  if (spinner_threads > 0) spinner.start();
  const int result = RUN_ALL_TESTS();
  if (after) after();
  return result;
}

}  // namespace testing
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_ROS_ROSTEST_MAIN_H_
