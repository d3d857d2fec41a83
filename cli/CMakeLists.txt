add_executable(hoistdyn main.c cli_common.c cmd_run.c cmd_modes.c cmd_backends.c cmd_compare.c cmd_analyze.c cmd_sweep.c
               campaign_plan.c campaign_draw.c campaign_row.c campaign_journal.c campaign_pool.c campaign_mpi.c
               campaign_stats.c campaign_output.c)
target_link_libraries(hoistdyn hoistdyn_core hoistdyn_backends hoistdyn_analysis)
# Campaigns over MPI ranks (campaign_mpi.c); without it sweep uses local worker processes only.
if(HD_WITH_MPI)
  target_link_libraries(hoistdyn MPI::MPI_C)
  target_compile_definitions(hoistdyn PRIVATE HD_WITH_MPI)
endif()
