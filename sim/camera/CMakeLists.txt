# sb::camera: the simulated overhead camera (OSMesa static scene + per-frame
# ray-cast bodies). GL entry points come from libOSMesa itself (Mesa 22
# llvmpipe exports them), so no separate libGL is linked.
add_library(sb_camera
  camera_geometry.cc
  renderer.cc
  static_scene.cc
)
add_library(sb::camera ALIAS sb_camera)
target_link_libraries(sb_camera
  PUBLIC sb::common OpenCV::core
  PRIVATE OpenCV::imgproc PkgConfig::OSMESA)
