<launch>
  <!-- Pioneer P3-DX base over ARCOS (p3dx_base_node, RosAria's topics: cmd_vel in,
       odom + tf, battery_voltage, motors_state, bumper_state, sonar, /diagnostics out).
         roslaunch bayes_imitation base.launch port:=/dev/ttyUSB0
       Without hardware: rosrun bayes_imitation arcos_emulator \
         world:=... (see docs/arcos_protocol.md), then port:=/tmp/p3dx -->
  <arg name="port" default="/dev/ttyUSB0" />
  <arg name="baud" default="9600" />
  <arg name="cmd_vel_timeout" default="0.6" />
  <arg name="robot" default="p3dx_aria" doc="robots/NAME.yaml: limits and the arcos block" />
  <arg name="robot_file" default="$(find bayes_imitation)/robots/$(arg robot).yaml" />
  <arg name="sip_timeout" default="1.0" />
  <arg name="reconnect_max" default="4.0" />

  <node pkg="bayes_imitation" type="p3dx_base_node" name="p3dx_base_node" output="screen">
    <param name="port" value="$(arg port)" />
    <param name="baud" value="$(arg baud)" />
    <param name="cmd_vel_timeout" value="$(arg cmd_vel_timeout)" />
    <param name="robot_file" value="$(arg robot_file)" />
    <param name="sip_timeout" value="$(arg sip_timeout)" />
    <param name="reconnect_max" value="$(arg reconnect_max)" />
  </node>
</launch>
