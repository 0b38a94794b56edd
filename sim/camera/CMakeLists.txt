# sb::camera_config: the camera's configuration, frames and projection maths,
# always built (configs are read, validated and recorded without the camera).
add_library(sb_camera_config camera_geometry.cc)
add_library(sb::camera_config ALIAS sb_camera_config)
target_link_libraries(sb_camera_config PUBLIC sb::common OpenCV::core)

# sb::camera: the simulated overhead camera (OSMesa static scene + per-frame
# ray-cast bodies). GL entry points come from libOSMesa itself (Mesa 22
# llvmpipe exports them), so no separate libGL is linked.
if(SB_WITH_OSMESA)
  add_library(sb_camera
    renderer.cc
    static_scene.cc
  )
  add_library(sb::camera ALIAS sb_camera)
  target_link_libraries(sb_camera
    PUBLIC sb::camera_config
    PRIVATE OpenCV::imgproc PkgConfig::OSMESA)
endif()
