# The MuJoCo backend plugin; skipped (with a message) where libmujoco-dev is not installed.
# Found by header and library rather than by MuJoCo's CMake package, which also demands
# OpenGL development files that a plugin without rendering does not need.
option(HD_WITH_MUJOCO "Build the MuJoCo backend plugin when libmujoco-dev is installed" ON)
if(NOT HD_WITH_MUJOCO)
  message(STATUS "HD_WITH_MUJOCO is OFF: the mujoco backend plugin is skipped")
  return()
endif()
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
  message(STATUS "MuJoCo (libmujoco-dev) not found: the mujoco backend plugin is skipped")
  return()
endif()
add_library(hd_backend_mujoco MODULE hd_mujoco_backend.c hd_mujoco_model.c)
target_include_directories(hd_backend_mujoco PRIVATE ${CMAKE_SOURCE_DIR}/backends)
# MuJoCo's headers are not -Wstrict-prototypes clean: system includes, our code stays strict
target_include_directories(hd_backend_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(hd_backend_mujoco PRIVATE ${MUJOCO_LIBRARY} m)
set_target_properties(hd_backend_mujoco PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${HD_PLUGIN_BUILD_DIR})
install(TARGETS hd_backend_mujoco LIBRARY DESTINATION ${HD_PLUGIN_INSTALL_DIR})
message(STATUS "MuJoCo ${MUJOCO_LIBRARY}: backend plugin mujoco")
set(HD_HAVE_MUJOCO ON PARENT_SCOPE)
