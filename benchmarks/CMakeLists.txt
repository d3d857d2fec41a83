add_executable(bench_trip bench_trip.c)
target_link_libraries(bench_trip hoistdyn_core)
add_executable(bench_cwt bench_cwt.c)
target_link_libraries(bench_cwt hoistdyn_analysis)
