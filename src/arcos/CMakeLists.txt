# bayes_imitation_arcos: the Pioneer's ARCOS client protocol (codec, robot
# file block, odometry) and the base driver on the HAL, over
# bayes_imitation_serial. Core + POSIX + yaml-cpp only: no catkin include or library.
find_package(Threads REQUIRED)
add_library(bayes_imitation_arcos
  ${PROJECT_SOURCE_DIR}/src/arcos/arcos_codec.cc
  ${PROJECT_SOURCE_DIR}/src/arcos/arcos_driver.cc
  ${PROJECT_SOURCE_DIR}/src/arcos/arcos_params.cc
  ${PROJECT_SOURCE_DIR}/src/arcos/odometry.cc
)
target_include_directories(bayes_imitation_arcos PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_arcos PUBLIC bayes_imitation_core bayes_imitation_serial
  yaml-cpp Threads::Threads)

# The emulated P3-DX (MobileSim's role): ARCOS on a pseudo-terminal driving a
# simulator world that the emulated URG can scan too.
add_library(bayes_imitation_arcos_emulator
  ${PROJECT_SOURCE_DIR}/src/arcos/arcos_emulator.cc
  ${PROJECT_SOURCE_DIR}/src/arcos/robot_world.cc
)
target_include_directories(bayes_imitation_arcos_emulator PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_arcos_emulator PUBLIC bayes_imitation_arcos
  bayes_imitation_sim bayes_imitation_urg_emulator Threads::Threads)

add_executable(arcos_emulator ${PROJECT_SOURCE_DIR}/src/arcos/arcos_emulator_main.cc)
target_link_libraries(arcos_emulator bayes_imitation_arcos_emulator)

install(TARGETS bayes_imitation_arcos bayes_imitation_arcos_emulator
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS arcos_emulator RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
