add_executable(hoistdyn main.c cli_common.c cmd_run.c cmd_modes.c cmd_backends.c cmd_compare.c compare_work_precision.c cmd_analyze.c cmd_sweep.c cmd_conformance.c)
target_link_libraries(hoistdyn hoistdyn_core hoistdyn_backends hoistdyn_analysis)
