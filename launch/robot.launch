<?xml version="1.0"?>
<!-- The real robot: URG laser (urg_driver_node), the P3-DX base
     (p3dx_base_node over ARCOS: cmd_vel in, odom out), robot_state_publisher
     for base_link -> laser, and imitation_node in run mode (or learn mode).
       roslaunch bayes_imitation robot.launch serial_port:=/dev/ttyACM0 base_port:=/dev/ttyUSB0 model:=$HOME/s1.model
     base_driver:=arcos (default) is this package's driver; rosaria starts
     RosAria instead (not in Debian: build it with ARIA); none starts no base
     driver (bring your own: cmd_vel in, nav_msgs/Odometry on odom).
     Without hardware, against arcos_emulator (both devices, one world):
       rosrun bayes_imitation arcos_emulator -world ... -link /tmp/p3dx -urg-link /tmp/urg
       roslaunch bayes_imitation robot.launch serial_port:=/tmp/urg base_port:=/tmp/p3dx ...
     (see README, "Real robot").
     A `place` model (docs/models.md) localises in the map it learned from the
     laser and needs only the odometry's increments, so it works with RosAria's
     odometry, which starts at zero where the robot is switched on; its rviz
     markers are drawn in odom (place_frame): switched on where teaching began,
     the robot's taught frame is the odometry's origin. -->
<launch>
  <arg name="serial_port" default="/dev/ttyACM0" doc="URG laser"/>
  <arg name="model" default="" doc="run mode: the model; learn mode: learned on exit if set"/>
  <arg name="mode" default="run" doc="run or learn"/>
  <arg name="feature_model" default="" doc="learn mode: the feature model (docs/models.md); empty: the package's default. The base's odometry starts at zero where the driver first connects (RosAria's does): place uses only its increments and works with it, the laser-only models (paper, side_weighted, ...) need none, config needs the same switch-on pose for teaching and every run"/>
  <arg name="place_frame" default="odom" doc="frame of the place markers (a localising model such as place): odom, because a robot switched on where teaching began has its taught frame at the odometry's origin"/>
  <arg name="log" default="" doc="learn: the log; run: corrections; empty: a new imitation_*_TIME.log in ROS_HOME (~/.ros)"/>
  <arg name="overwrite_log" default="false" doc="allow replacing an existing log"/>
  <arg name="robot" default="p3dx_aria" doc="robots/NAME.yaml and urdf/NAME.urdf of the real P3DX"/>
  <arg name="base_driver" default="arcos" doc="arcos (p3dx_base_node), rosaria (RosAria, must be installed) or none"/>
  <arg name="base_port" default="/dev/ttyUSB0" doc="serial port of the P3DX's ARCOS"/>
  <arg name="base_baud" default="9600" doc="ARCOS boots at 9600"/>
  <!-- An unknown base_driver fails here, naming the value, instead of starting no base. -->
  <arg name="base_driver_is_known" value="$(eval ['arcos', 'rosaria', 'none'].index(arg('base_driver')) >= 0)"/>
  <arg name="cmd_vel_timeout" default="0.6" doc="base: zero velocity after this long without cmd_vel"/>
  <arg name="seed" default="0"/>
  <arg name="rviz" default="false"/>

  <param name="use_sim_time" value="false"/>
  <param name="robot_description" textfile="$(find bayes_imitation)/urdf/$(arg robot).urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <include file="$(find bayes_imitation)/launch/urg.launch">
    <arg name="serial_port" value="$(arg serial_port)"/>
  </include>

  <include if="$(eval arg('base_driver') == 'arcos')" file="$(find bayes_imitation)/launch/base.launch">
    <arg name="port" value="$(arg base_port)"/>
    <arg name="baud" value="$(arg base_baud)"/>
    <arg name="cmd_vel_timeout" value="$(arg cmd_vel_timeout)"/>
    <arg name="robot" value="$(arg robot)"/>
  </include>

  <!-- RosAria: cmd_vel in (m/s, rad/s), odometry on pose; remapped to our names. -->
  <node if="$(eval arg('base_driver') == 'rosaria')" pkg="rosaria" type="RosAria" name="RosAria" output="screen">
    <param name="port" value="$(arg base_port)"/>
    <remap from="RosAria/cmd_vel" to="cmd_vel"/>
    <remap from="RosAria/pose" to="odom"/>
  </node>

  <node pkg="bayes_imitation" type="imitation_node" name="imitation_node" output="screen" required="true">
    <param name="mode" value="$(arg mode)"/>
    <param name="model" value="$(arg model)"/>
    <param name="learn_on_exit" value="$(eval arg('mode') == 'learn' and arg('model') != '')"/>
    <param name="feature_model" value="$(arg feature_model)"/>
    <param name="log" value="$(arg log)"/>
    <param name="overwrite_log" value="$(arg overwrite_log)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="robot_file" value="$(find bayes_imitation)/robots/$(arg robot).yaml"/>
    <param name="place_frame" value="$(arg place_frame)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find bayes_imitation)/rviz/imitation.rviz -f odom"/>
</launch>
