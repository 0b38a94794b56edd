# sb::vision: calibration (image -> world), colour classes, ball detector
# (dynamic window + seeded region growing), robot detector, pipeline.
# No Box2D, no GL: it works on any BGR image.
add_library(sb_vision
  blobs.cc
  scale_map.cc
  calibration.cc
  colors.cc
  color_learning.cc
  ball_detector.cc
  robot_detector.cc
  pipeline.cc
)
add_library(sb::vision ALIAS sb_vision)
target_include_directories(sb_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sb_vision PUBLIC sb::common OpenCV::core OpenCV::imgproc OpenCV::calib3d
  Eigen3::Eigen)
