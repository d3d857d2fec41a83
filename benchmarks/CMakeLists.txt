add_executable(bench_trip bench_trip.c)
target_link_libraries(bench_trip hoistdyn_core)
