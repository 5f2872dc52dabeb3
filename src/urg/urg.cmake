# bayes_imitation_urg: Hokuyo URG driver (SCIP 2.0 codec, termios serial port,
# session, reconnecting driver) over bayes_imitation_serial. Core + POSIX only: no catkin include or library.
find_package(Threads REQUIRED)
add_library(bayes_imitation_urg
  ${PROJECT_SOURCE_DIR}/src/urg/clock_sync.cc
  ${PROJECT_SOURCE_DIR}/src/urg/scip_codec.cc
  ${PROJECT_SOURCE_DIR}/src/urg/urg_driver.cc
  ${PROJECT_SOURCE_DIR}/src/urg/urg_session.cc
)
target_include_directories(bayes_imitation_urg PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_urg PUBLIC bayes_imitation_core bayes_imitation_serial
  Threads::Threads)

# The emulated URG-04LX on a pseudo-terminal, for tests and for trying the
# driver without hardware.
add_library(bayes_imitation_urg_emulator
  ${PROJECT_SOURCE_DIR}/src/urg/urg_emulator.cc
)
target_include_directories(bayes_imitation_urg_emulator PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_urg_emulator PUBLIC bayes_imitation_urg Threads::Threads)

# What the emulated URG sees in a simulator world (Box2D ray casts).
add_library(bayes_imitation_urg_world_scene ${PROJECT_SOURCE_DIR}/src/urg/world_scene.cc)
target_include_directories(bayes_imitation_urg_world_scene PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_urg_world_scene PUBLIC
  bayes_imitation_urg_emulator bayes_imitation_sim)

add_executable(urg_emulator ${PROJECT_SOURCE_DIR}/src/urg/urg_emulator_main.cc)
target_link_libraries(urg_emulator bayes_imitation_urg_world_scene bayes_imitation_urg_emulator)

install(TARGETS bayes_imitation_urg bayes_imitation_urg_emulator bayes_imitation_urg_world_scene
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS urg_emulator RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
