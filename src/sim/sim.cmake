# bayes_imitation_sim: the Box2D simulator of the P3DX + URG and its worlds.
# core + Box2D + urdfdom + yaml-cpp; no catkin headers or libraries.
add_library(bayes_imitation_sim
  ${PROJECT_SOURCE_DIR}/src/sim/box2d_profile_timer.cc
  ${PROJECT_SOURCE_DIR}/src/sim/diff_drive.cc
  ${PROJECT_SOURCE_DIR}/src/sim/laser.cc
  ${PROJECT_SOURCE_DIR}/src/sim/pacer.cc
  ${PROJECT_SOURCE_DIR}/src/sim/scan_feed.cc
  ${PROJECT_SOURCE_DIR}/src/sim/simulator.cc
  ${PROJECT_SOURCE_DIR}/src/sim/urdf_mount.cc
  ${PROJECT_SOURCE_DIR}/src/sim/velocity_script.cc
  ${PROJECT_SOURCE_DIR}/src/sim/world.cc
  ${PROJECT_SOURCE_DIR}/src/sim/yaml_block.cc
)
target_include_directories(bayes_imitation_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_sim PUBLIC bayes_imitation_core box2d::box2d yaml-cpp
  PRIVATE urdfdom::urdfdom_model)

install(TARGETS bayes_imitation_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
