# Command-line tools of the core (plain C++, no ROS): learn, inspect, cells,
# merge. They share argument parsing and error reporting in tool_common.
add_library(bayes_imitation_tool_common STATIC ${PROJECT_SOURCE_DIR}/src/tools/tool_common.cc)
target_link_libraries(bayes_imitation_tool_common PUBLIC bayes_imitation_core)

foreach(tool learn inspect cells merge)
  add_executable(${tool} ${PROJECT_SOURCE_DIR}/src/tools/${tool}.cc)
  target_link_libraries(${tool} bayes_imitation_tool_common bayes_imitation_core)
  install(TARGETS ${tool} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
