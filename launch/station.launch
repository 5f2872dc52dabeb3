<?xml version="1.0"?>
<!-- The operator's computer: keyboard teleop in its own terminal and rviz,
     talking to the robot's computer (robot.launch: drivers, imitation_node
     and the ROS master) over the network.
       export ROS_MASTER_URI=http://ROBOT:11311   (the robot's master)
       export ROS_IP=THIS_MACHINES_ADDRESS        (or ROS_HOSTNAME, resolvable from the robot)
       roslaunch bayes_imitation station.launch
     docs/two_hosts.md has the robot's side and what to check. The keys are
     teleop_keyboard's (README, "Teach and run"): they go to teleop/cmd_vel,
     where imitation_node lets the operator take over. -->
<launch>
  <arg name="teleop" default="true" doc="start teleop_keyboard"/>
  <arg name="own_terminal" default="true" doc="teleop_keyboard in a terminal of its own (false: in roslaunch's terminal)"/>
  <arg name="terminal" default="xterm -e" doc="the launch-prefix that opens that terminal, e.g. 'gnome-terminal --wait --'"/>
  <arg name="key_timeout" default="0.5" doc="s after the last key the robot stops; 0: keep going"/>
  <arg name="rviz" default="true"/>
  <arg name="fixed_frame" default="odom" doc="rviz fixed frame: odom on the real robot, map in the simulator"/>

  <group if="$(arg teleop)">
    <node if="$(arg own_terminal)" pkg="bayes_imitation" type="teleop_keyboard" name="teleop_keyboard"
          launch-prefix="$(arg terminal)" output="screen" required="true">
      <param name="key_timeout" value="$(arg key_timeout)"/>
    </node>
    <node unless="$(arg own_terminal)" pkg="bayes_imitation" type="teleop_keyboard" name="teleop_keyboard"
          output="screen" required="true">
      <param name="key_timeout" value="$(arg key_timeout)"/>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find bayes_imitation)/rviz/imitation.rviz -f $(arg fixed_frame)"/>
</launch>
