# imitation_node: teleop learning, autonomous run with takeover, rviz markers.
# The library holds the rviz view and the parameters; the node converts and forwards.
add_library(bayes_imitation_imitation_node
  ${CMAKE_CURRENT_LIST_DIR}/imitation_markers.cc
  ${CMAKE_CURRENT_LIST_DIR}/imitation_options.cc
  ${CMAKE_CURRENT_LIST_DIR}/place_markers.cc
)
target_include_directories(bayes_imitation_imitation_node PUBLIC
  ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(bayes_imitation_imitation_node PUBLIC
  bayes_imitation_ros_conversion bayes_imitation_ros_params bayes_imitation_core ${catkin_LIBRARIES})
add_dependencies(bayes_imitation_imitation_node ${catkin_EXPORTED_TARGETS})

add_executable(imitation_node ${CMAKE_CURRENT_LIST_DIR}/imitation_node.cc)
target_link_libraries(imitation_node bayes_imitation_imitation_node)
install(TARGETS bayes_imitation_imitation_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS imitation_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The operator's keyboard (teleop_twist_keyboard keys), on teleop/cmd_vel.
# catkin_install_python only turns "env python" into "env python3", which on
# PATH may find a python3 without rospy (e.g. pyenv); the installed copy is
# pinned to the interpreter catkin was configured with (scripts/setup passes
# /usr/bin/python3). The source keeps "#!/usr/bin/env python3".
set(teleop_keyboard_source ${PROJECT_SOURCE_DIR}/scripts/teleop_keyboard)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${teleop_keyboard_source})
file(READ ${teleop_keyboard_source} teleop_keyboard_text)
string(REGEX REPLACE "^#![^\n]*\n" "#!${PYTHON_EXECUTABLE}\n" teleop_keyboard_text
  "${teleop_keyboard_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/installspace/teleop_keyboard "${teleop_keyboard_text}")
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/installspace/teleop_keyboard
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
