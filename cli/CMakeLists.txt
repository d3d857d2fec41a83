# The subcommands as a library, so that the command-line fuzz target (fuzz/) can call their
# argument handling; the program is main.c on top.
add_library(hoistdyn_cli STATIC cli_common.c cmd_run.c cmd_modes.c cmd_backends.c cmd_compare.c cmd_analyze.c cmd_sweep.c)
target_include_directories(hoistdyn_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hoistdyn_cli PUBLIC hoistdyn_core hoistdyn_backends hoistdyn_analysis)
add_executable(hoistdyn main.c)
target_link_libraries(hoistdyn hoistdyn_cli)
