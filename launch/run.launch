<?xml version="1.0"?>
<!-- Run: the simulated P3DX driven by a learned model; the operator may take
     over at any time with teleop_keyboard (those scans are recorded as
     corrections in `log`), autonomy resumes after takeover_quiet_time or on `r`.
       roslaunch bayes_imitation run.launch world:=scenario1 model:=$HOME/s1.model
       rosrun bayes_imitation teleop_keyboard                       (optional)
       rosservice call /imitation/set_autonomy "data: false"        (pause; true resumes) -->
<launch>
  <arg name="world" default="scenario1" doc="name in worlds/ or a path"/>
  <arg name="model" default="" doc="model file written by learn or learn_on_exit (required; the node names it if it is missing or invalid)"/>
  <arg name="start" default="" doc="start pose name of the world; empty: its first"/>
  <arg name="rviz" default="true"/>
  <arg name="odometry_origin" default="world" doc="sim odometry: world, or start (zero at the start, as RosAria's)"/>
  <arg name="odometry_scale_error" default="0" doc="sim odometry translation scale error, percent"/>
  <arg name="odometry_drift" default="0" doc="sim odometry heading drift, deg per metre"/>
  <arg name="seed" default="0" doc="seed of the policy's sampling and of the simulator"/>
  <arg name="log" default="" doc="operator corrections; empty: a new imitation_*_TIME.log in ROS_HOME (~/.ros)"/>
  <arg name="overwrite_log" default="false" doc="allow replacing an existing log"/>
  <arg name="robot" default="p3dx" doc="robots/NAME.yaml and urdf/NAME.urdf"/>
  <arg name="fallback" default="nearest" doc="unseen cell: nearest or stop"/>
  <arg name="takeover_quiet_time" default="2.0" doc="s without operator command before autonomy resumes; 0: only on resume"/>
  <arg name="start_paused" default="false"/>
  <arg name="use_sim_time" default="true" doc="every node on the simulator's /clock"/>
  <arg name="text_x" default="2.55" doc="rviz cell text position in map, m (below the paper's arenas)"/>
  <arg name="text_y" default="-0.5"/>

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
    <param name="mode" value="run"/>
    <param name="model" value="$(arg model)"/>
    <param name="log" value="$(arg log)"/>
    <param name="overwrite_log" value="$(arg overwrite_log)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="fallback" value="$(arg fallback)"/>
    <param name="takeover_quiet_time" value="$(arg takeover_quiet_time)"/>
    <param name="start_paused" value="$(arg start_paused)"/>
    <param name="robot_file" value="$(find bayes_imitation)/robots/$(arg robot).yaml"/>
    <param name="text_frame" value="map"/>
    <param name="text_x" value="$(arg text_x)"/>
    <param name="text_y" value="$(arg text_y)"/>
    <param name="text_z" value="0.5"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find bayes_imitation)/rviz/imitation.rviz"/>
</launch>
