# bayes_imitation_hal: the policy loop that runs against the HAL interfaces
# (robot base + range device) only, shared by the simulator tools and nodes.
add_library(bayes_imitation_hal
  policy_loop.cc
)
target_include_directories(bayes_imitation_hal PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_hal PUBLIC bayes_imitation_core)

install(TARGETS bayes_imitation_hal
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
