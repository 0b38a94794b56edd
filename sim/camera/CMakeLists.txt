# sb::camera_config: the camera's configuration, frames and projection maths,
# always built (configs are read, validated and recorded without the camera).
add_library(sb_camera_config camera_geometry.cc)
add_library(sb::camera_config ALIAS sb_camera_config)
target_link_libraries(sb_camera_config PUBLIC sb::common OpenCV::core)

# The static-scene call list and its encoding, shared by the camera and the
# rasteriser program (no GL, no OpenCV).
add_library(sb_camera_gl_list gl_list.cc)
target_include_directories(sb_camera_gl_list PUBLIC ${PROJECT_SOURCE_DIR})

# sb::camera: the simulated overhead camera (OSMesa static scene + per-frame
# ray-cast bodies). Only soccerbench-scene links libOSMesa (and through it libLLVM):
# the camera records the static scene's GL calls and that child process rasterises
# them, so a match process never maps those ~60 MB. GL entry points come from
# libOSMesa itself (Mesa 22 llvmpipe exports them), so no separate libGL is linked.
if(SB_WITH_OSMESA)
  add_executable(soccerbench_scene scene_helper.cc)
  set_target_properties(soccerbench_scene PROPERTIES
    OUTPUT_NAME soccerbench-scene
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
  target_link_libraries(soccerbench_scene PRIVATE sb_camera_gl_list PkgConfig::OSMESA)

  add_library(sb_camera
    gl_client.cc
    renderer.cc
    scene_cache.cc
    static_scene.cc
  )
  add_library(sb::camera ALIAS sb_camera)
  target_link_libraries(sb_camera
    PUBLIC sb::camera_config
    PRIVATE OpenCV::imgproc sb_camera_gl_list)
  # The build's own rasteriser, for programs that do not sit beside it (tests).
  target_compile_definitions(sb_camera PRIVATE
    SB_SCENE_HELPER_BUILD_PATH="$<TARGET_FILE:soccerbench_scene>")
  add_dependencies(sb_camera soccerbench_scene)
endif()
