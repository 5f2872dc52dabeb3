<?xml version="1.0"?>
<!-- The simulated P3DX + URG in one of the paper's worlds:
       roslaunch bayes_imitation sim.launch world:=scenario1 rviz:=true
     Drive it with cmd_vel (e.g. rosrun bayes_imitation teleop_keyboard).
     Lift and replace: rosservice call /sim_node/reset, a geometry_msgs/Pose2D
     on set_pose, or rviz's "2D Pose Estimate" (initialpose). -->
<launch>
  <arg name="world" default="scenario1" doc="name in worlds/ (scenario1, scenario2, scenario3, box) or a path"/>
  <arg name="urdf" default="p3dx" doc="urdf/NAME.urdf; must match the world's robot file (p3dx or p3dx_aria)"/>
  <arg name="rviz" default="true"/>
  <arg name="use_sim_time" default="false" doc="sim_node publishes /clock and stamps in sim time"/>
  <arg name="speed" default="1.0" doc="times real time; 0 = as fast as possible (use_sim_time only)"/>
  <arg name="seed" default="0"/>
  <arg name="start" default="" doc="start pose name; empty = the world's first"/>
  <arg name="odometry_origin" default="world" doc="world: odom reads the true pose at the start; start: (0, 0, 0) there, as RosAria's"/>
  <arg name="odometry_scale_error" default="0" doc="odometry translation scale error, percent"/>
  <arg name="odometry_drift" default="0" doc="odometry heading drift, deg per metre travelled"/>

  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <param name="robot_description" textfile="$(find bayes_imitation)/urdf/$(arg urdf).urdf"/>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node pkg="bayes_imitation" type="sim_node" name="sim_node" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="worlds_dir" value="$(find bayes_imitation)/worlds"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="start" value="$(arg start)"/>
    <param name="odometry_origin" value="$(arg odometry_origin)"/>
    <param name="odometry_scale_error" value="$(arg odometry_scale_error)"/>
    <param name="odometry_drift" value="$(arg odometry_drift)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find bayes_imitation)/rviz/sim.rviz"/>
</launch>
