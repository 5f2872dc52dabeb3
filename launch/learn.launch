<?xml version="1.0"?>
<!-- Teach: the simulated P3DX in a world, imitation_node recording every scan
     with the robot's velocities, rviz with the imitation view.
       roslaunch bayes_imitation learn.launch world:=scenario1 log:=$HOME/s1.log model:=$HOME/s1.model
     then, in a second terminal, drive (the node prints this hint too):
       rosrun bayes_imitation teleop_keyboard
     Ctrl-C ends the session: the log is complete and, with model set, learned. -->
<launch>
  <arg name="world" default="scenario1" doc="name in worlds/ or a path"/>
  <arg name="log" default="" doc="scan log to write; empty: a new imitation_*_TIME.log in ROS_HOME (~/.ros)"/>
  <arg name="overwrite_log" default="false" doc="allow replacing an existing log"/>
  <arg name="model" default="" doc="learn this model from the log on exit; empty: do not learn"/>
  <arg name="feature_model" default="" doc="feature model learned (docs/models.md; `rosrun bayes_imitation learn --list-models` lists them); empty: the package's default. config needs odom in the taught frame (odometry_origin world), place only its increments (odometry_origin start works)"/>
  <arg name="rviz" default="true"/>
  <arg name="start" default="" doc="start pose name of the world; empty: its first"/>
  <arg name="robot" default="p3dx" doc="robots/NAME.yaml and urdf/NAME.urdf (p3dx or p3dx_aria)"/>
  <arg name="velocity_source" default="odom" doc="odom (measured, as the paper) or command"/>
  <arg name="use_sim_time" default="true" doc="every node on the simulator's /clock"/>
  <arg name="text_x" default="2.55" doc="rviz cell text position in map, m (below the paper's arenas)"/>
  <arg name="text_y" default="-0.5"/>
  <arg name="odometry_origin" default="world" doc="sim odometry: world, or start (zero at the start, as RosAria's)"/>
  <arg name="odometry_scale_error" default="0" doc="sim odometry translation scale error, percent"/>
  <arg name="odometry_drift" default="0" doc="sim odometry heading drift, deg per metre"/>
  <arg name="seed" default="0"/>

  <include file="$(find bayes_imitation)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="urdf" value="$(arg robot)"/>
    <arg name="rviz" value="false"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
    <arg name="start" value="$(arg start)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="odometry_origin" value="$(arg odometry_origin)"/>
    <arg name="odometry_scale_error" value="$(arg odometry_scale_error)"/>
    <arg name="odometry_drift" value="$(arg odometry_drift)"/>
  </include>

  <node pkg="bayes_imitation" type="imitation_node" name="imitation_node" output="screen" required="true">
    <param name="mode" value="learn"/>
    <param name="log" value="$(arg log)"/>
    <param name="overwrite_log" value="$(arg overwrite_log)"/>
    <param name="model" value="$(arg model)"/>
    <param name="learn_on_exit" value="$(eval arg('model') != '')"/>
    <param name="feature_model" value="$(arg feature_model)"/>
    <param name="velocity_source" value="$(arg velocity_source)"/>
    <param name="robot_file" value="$(find bayes_imitation)/robots/$(arg robot).yaml"/>
    <param name="text_frame" value="map"/>
    <param name="text_x" value="$(arg text_x)"/>
    <param name="text_y" value="$(arg text_y)"/>
    <param name="text_z" value="0.5"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find bayes_imitation)/rviz/imitation.rviz"/>
</launch>
