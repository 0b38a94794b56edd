# sb::predict: ball predictors (the paper's g-h filter, a Kalman filter with
# rolling deceleration and wall bounces) and the robot pose filter.
# Plain code on plain data: depends on sb::common and Eigen only.
add_library(sb_predict
  roll.cc
  ball_filter.cc
  gh_filter.cc
  kalman_filter.cc
  robot_filter.cc
)
add_library(sb::predict ALIAS sb_predict)
target_include_directories(sb_predict PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sb_predict PUBLIC sb::common Eigen3::Eigen)
