# Timing of the predictors (Google Benchmark).
sb_add_benchmark(predict_bench SOURCES predict_bench.cc LIBS sb::predict)

# Prediction error vs horizon (plain main; exits 1 on a regression). Ground truth
# from the simulator (default) or from RollBall (--truth roll).
add_executable(predict_error predictor_error.cc)
target_link_libraries(predict_error PRIVATE sb::predict OpenCV::core OpenCV::imgproc
  OpenCV::imgcodecs)
target_link_libraries(predict_error PRIVATE sb::sim)
target_compile_definitions(predict_error PRIVATE SB_HAVE_SIM=1)
