# The backend registry (plugin loading, probing in child processes, engine options, the
# isolating proxy) and the built-in co-simulation backend.
add_library(hoistdyn_backends STATIC hd_registry.c hd_probe.c hd_options.c hd_isolate.c hd_conformance.c
            native_cosim/hd_native_cosim.c)
target_include_directories(hoistdyn_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/core)
target_compile_definitions(hoistdyn_backends PRIVATE
  HD_BUILD_PLUGIN_DIR="${HD_PLUGIN_BUILD_DIR}" HD_INSTALL_PLUGIN_DIR="${HD_PLUGIN_INSTALL_DIR}")
target_link_libraries(hoistdyn_backends PUBLIC hoistdyn_core ${CMAKE_DL_LIBS} m)
