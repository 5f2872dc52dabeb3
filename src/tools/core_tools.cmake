# Command-line tools of the core (plain C++, no ROS): learn, inspect, cells,
# merge, unlearn, explain. They share argument parsing and error reporting in
# tool_common.
add_library(bayes_imitation_tool_common STATIC ${PROJECT_SOURCE_DIR}/src/tools/tool_common.cc)
target_link_libraries(bayes_imitation_tool_common PUBLIC bayes_imitation_core)

foreach(tool learn inspect cells merge unlearn explain)
  add_executable(${tool} ${PROJECT_SOURCE_DIR}/src/tools/${tool}.cc)
  target_link_libraries(${tool} bayes_imitation_tool_common bayes_imitation_core)
  install(TARGETS ${tool} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# inspect --plot: the heatmaps are drawn by scripts/plot_coverage (matplotlib),
# found beside the installed executable or, in the build tree, in the sources.
target_sources(inspect PRIVATE ${PROJECT_SOURCE_DIR}/src/tools/coverage_plot.cc)
target_compile_definitions(inspect PRIVATE BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catkin_install_python(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_coverage
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
