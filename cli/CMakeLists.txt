# CSV number formatting without printf (numfmt.h), also tested on its own
add_library(hd_numfmt STATIC numfmt.c)
target_include_directories(hd_numfmt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hd_numfmt PUBLIC m)
add_executable(hoistdyn main.c cli_common.c cmd_run.c cmd_modes.c cmd_backends.c cmd_compare.c cmd_analyze.c cmd_sweep.c cmd_report.c cmd_study.c)
target_link_libraries(hoistdyn hd_numfmt hoistdyn_core hoistdyn_backends hoistdyn_analysis hoistdyn_report)
