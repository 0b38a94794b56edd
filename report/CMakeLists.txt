# sb::report: pictures: orbit plots (the paper's Figure 5), interval plots
# (sweeps), match videos, trajectory CSV logs.
add_library(sb_report
  ecdf_plot.cc
  forest_plot.cc
  interval_plot.cc
  labels.cc
  trajectory.cc
  video.cc
)
add_library(sb::report ALIAS sb_report)
target_link_libraries(sb_report PUBLIC sb::match sb::io OpenCV::core OpenCV::imgproc
  sb::codec)
