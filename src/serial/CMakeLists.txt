# bayes_imitation_serial: a termios serial port in raw 8N1 mode and the
# pseudo-terminal and control channel of an emulated device, shared by the
# URG driver and the ARCOS base driver. POSIX only: no catkin include or library.
add_library(bayes_imitation_serial
  ${PROJECT_SOURCE_DIR}/src/serial/emulator_control.cc
  ${PROJECT_SOURCE_DIR}/src/serial/pseudo_terminal.cc
  ${PROJECT_SOURCE_DIR}/src/serial/serial_port.cc
)
target_include_directories(bayes_imitation_serial PUBLIC ${PROJECT_SOURCE_DIR}/include)
install(TARGETS bayes_imitation_serial
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
