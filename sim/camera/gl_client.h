#pragma once
// Internal to sb::camera: runs a static-scene job (sim/camera/gl_list.h) in the
// soccerbench-scene child process and returns its pixels.

#include <string>

#include <opencv2/core.hpp>

#include "sim/camera/gl_list.h"

namespace sb::camera::internal {

/// The rasteriser program: $SOCCERBENCH_SCENE_HELPER when set, else soccerbench-scene
/// where common/locations.h says (installed, beside the executable, this build's).
/// std::runtime_error naming the places looked at when none is executable.
std::string SceneHelperPath();

/// Rasterises `job` in a child process: job.height x job.width CV_8UC4 RGBA, rows
/// bottom-up. std::runtime_error with the child's message when it fails, dies or
/// stays silent for two minutes (it is then killed).
cv::Mat RasteriseInChild(const gl::Job& job);

}  // namespace sb::camera::internal
