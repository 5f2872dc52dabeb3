# Targets of this folder: each unit's targets sit in its own *.cmake fragment
# so that modules can be added without editing a shared list.
file(GLOB fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT fragments)
foreach(fragment ${fragments})
  include(${fragment})
endforeach()
