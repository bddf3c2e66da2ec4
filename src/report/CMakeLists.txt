# HTML report and SVG figures (reads the files the other stages write).
sitfly_add_stage(report
  SOURCES svg_plot.cpp inputs.cpp report.cpp report_io.cpp sweep_figure.cpp
  DEPS sitfly_aero sitfly_common fmt::fmt)
