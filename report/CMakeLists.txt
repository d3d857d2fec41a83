# The HTML reports (docs/report.md): SVG figures written from C, the pages of run, sweep and
# study folders, and the verdicts on the paper's claims.
add_library(hoistdyn_report STATIC
  hd_strbuf.c
  hd_colormap.c
  hd_chart.c
  hd_html.c
  hd_table.c
  hd_report.c
  hd_report_run.c
  hd_report_sweep.c
  hd_report_overlay.c
  hd_report_claims.c
  hd_claims.c
)
target_include_directories(hoistdyn_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hoistdyn_report PUBLIC hoistdyn_analysis hoistdyn_core)
