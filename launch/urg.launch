<launch>
  <!-- Hokuyo URG laser (SCIP 2.0) on scan + /diagnostics. Parameter names are urg_node's.
       Without hardware: rosrun bayes_imitation urg_emulator (prints /dev/pts/N), then
       roslaunch bayes_imitation urg.launch serial_port:=/dev/pts/N -->
  <arg name="serial_port" default="/dev/ttyACM0" />
  <arg name="serial_baud" default="115200" />
  <arg name="frame_id" default="laser" />
  <arg name="angle_min" default="-3.15" />  <!-- rad, clamped to the sensor's first step -->
  <arg name="angle_max" default="3.15" />   <!-- rad, clamped to the sensor's last step -->
  <arg name="cluster" default="1" />
  <arg name="skip" default="0" />
  <arg name="time_offset" default="0.0" />
  <arg name="error_limit" default="4" />
  <arg name="read_timeout" default="1.0" />
  <arg name="reconnect_max" default="4.0" />
  <!-- rviz:=true opens rviz on the laser frame (config: rviz_config). -->
  <arg name="rviz" default="false" />
  <arg name="rviz_config" default="$(find bayes_imitation)/docs/urg.rviz" />

  <node pkg="bayes_imitation" type="urg_driver_node" name="urg_driver_node" output="screen"
        required="false" respawn="false">
    <param name="serial_port" value="$(arg serial_port)" />
    <param name="serial_baud" value="$(arg serial_baud)" />
    <param name="frame_id" value="$(arg frame_id)" />
    <param name="angle_min" value="$(arg angle_min)" />
    <param name="angle_max" value="$(arg angle_max)" />
    <param name="cluster" value="$(arg cluster)" />
    <param name="skip" value="$(arg skip)" />
    <param name="time_offset" value="$(arg time_offset)" />
    <param name="error_limit" value="$(arg error_limit)" />
    <param name="read_timeout" value="$(arg read_timeout)" />
    <param name="reconnect_max" value="$(arg reconnect_max)" />
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="urg_rviz"
        args="-d $(arg rviz_config) -f $(arg frame_id)" />
</launch>
