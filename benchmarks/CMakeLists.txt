add_executable(bench_trip bench_trip.c)
target_link_libraries(bench_trip hoistdyn_core)
add_executable(bench_backends bench_backends.c)
target_link_libraries(bench_backends hoistdyn_backends hoistdyn_core)
add_executable(bench_cwt bench_cwt.c)
target_link_libraries(bench_cwt hoistdyn_analysis)
add_executable(bench_modes bench_modes.c)
target_link_libraries(bench_modes hoistdyn_core)
add_executable(bench_lumped bench_lumped.c)
target_link_libraries(bench_lumped hoistdyn_core)
add_executable(bench_convergence bench_convergence.c)
target_link_libraries(bench_convergence hoistdyn_core)
# the campaign machinery (cli/campaign_*.c) per run against a bare trip
add_executable(bench_campaign bench_campaign.c ${CMAKE_SOURCE_DIR}/cli/campaign_row.c
               ${CMAKE_SOURCE_DIR}/cli/campaign_journal.c ${CMAKE_SOURCE_DIR}/cli/campaign_pool.c
               ${CMAKE_SOURCE_DIR}/cli/cli_common.c)
target_include_directories(bench_campaign PRIVATE ${CMAKE_SOURCE_DIR}/cli)
target_link_libraries(bench_campaign hoistdyn_analysis hoistdyn_core)
