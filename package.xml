<?xml version="1.0"?>
<package format="3">
  <name>bayes_imitation</name>
  <version>0.1.0</version>
  <description>
    Robot motion imitation with a Bayes network learned from teleoperation
    (Distance x Angle cells of a laser scan, Gaussian velocities per cell),
    with a Box2D simulator of a Pioneer P3DX and URG laser.
  </description>
  <maintainer email="maintainers@bayes-imitation.example.org">bayes_imitation maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>box2d</depend>
  <depend>urdfdom</depend>
  <depend>libceres-dev</depend>
  <depend>libnanoflann-dev</depend>

  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>google-benchmark</test_depend>
</package>
