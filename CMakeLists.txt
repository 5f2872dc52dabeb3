cmake_minimum_required(VERSION 3.16)
project(bayes_imitation)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs
  geometry_msgs
  message_generation
  nav_msgs
  rosbag
  roscpp
  sensor_msgs
  std_msgs
  std_srvs
  tf2
  tf2_ros
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(box2d REQUIRED)
find_package(urdfdom REQUIRED)
# The map's registration (core/localisation: pose graph, scan matching).
find_package(Ceres REQUIRED)
find_package(nanoflann REQUIRED)
find_package(benchmark QUIET)

# p3dx_base_node's bumper_state, shaped as RosAria's rosaria/BumperState.
add_message_files(FILES BumperState.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES bayes_imitation_core bayes_imitation_hal bayes_imitation_sim bayes_imitation_serial
            bayes_imitation_urg bayes_imitation_arcos
  CATKIN_DEPENDS diagnostic_msgs geometry_msgs message_runtime nav_msgs rosbag roscpp sensor_msgs std_msgs
                 std_srvs tf2 tf2_ros visualization_msgs
  DEPENDS EIGEN3 YAML_CPP
)

# One library per module; dependencies point one way: core <- hal <- sim <- experiments,
# urg <- ros.
# Only targets under src/ros and src/tools see catkin headers: the core links
# nothing from catkin (test/core/no_ros_headers_test checks the sources too).
# Each folder's targets live in its own CMakeLists.txt or *.cmake fragments.
add_subdirectory(src/core)
add_subdirectory(src/hal)
add_subdirectory(src/sim)
add_subdirectory(src/serial)
add_subdirectory(src/urg)
add_subdirectory(src/arcos)
add_subdirectory(src/experiments)
add_subdirectory(src/ros)
add_subdirectory(src/tools)
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  add_subdirectory(test)
endif()
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(DIRECTORY launch robots rviz urdf worlds
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
