# Only ROS targets live below this folder, so catkin headers are visible here
# (and nowhere in the core, sim or urg libraries).
include_directories(${catkin_INCLUDE_DIRS})

# Targets of this folder: each unit's targets sit in its own *.cmake fragment
# so that modules can be added without editing a shared list.
file(GLOB fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT fragments)
foreach(fragment ${fragments})
  include(${fragment})
endforeach()
