# scan -> cmd_vel latency of the real imitation_node (private rosmaster, node binary beside it).
add_executable(imitation_latency_bench ${CMAKE_CURRENT_LIST_DIR}/imitation_latency_bench.cc)
target_include_directories(imitation_latency_bench PRIVATE ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(imitation_latency_bench bayes_imitation_core benchmark::benchmark ${catkin_LIBRARIES})
add_dependencies(imitation_latency_bench imitation_node)
install(TARGETS imitation_latency_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
