# imgcodecs, videoio: the tests read the plots and videos back with OpenCV itself.
sb_add_test(report_test SOURCES trajectory_test.cc interval_plot_test.cc ecdf_plot_test.cc video_test.cc
  LIBS sb::report OpenCV::imgcodecs OpenCV::videoio LABELS report)
