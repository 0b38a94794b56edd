#pragma once
// `soccerbench detect --video`: the vision pipeline over a video file or an image
// sequence, tracked as in the match loop (dynamic windows centred on the ball
// predictor's pixel), written as one CSV row per frame.

#include <optional>
#include <string>
#include <vector>

#include "vision/calibration.h"
#include "vision/detections.h"
#include "vision/predict/ball_filter.h"

namespace sb::tools {

/// What to track and where to write it.
struct DetectVideoOptions {
  std::string video;  ///< .mp4/.avi/... file, or a glob of PNG/JPEG files ('frames/*.png')
  std::string calib;  ///< calibration YAML (named in messages)
  std::vector<std::string> other_inputs;  ///< further input files (never overwritten)
  double start_s = 0.0;                   ///< skip the frames before this time
  std::optional<int> frames;              ///< at most this many frames
  std::optional<double> period_s;         ///< seconds between frames (default: the video's fps)
  predict::PredictorKind predictor = predict::PredictorKind::kKalman;  ///< ball filter
  std::string csv;        ///< per-frame CSV (empty: none)
  std::string overlay;    ///< overlay video .avi (empty: none)
  bool progress = false;  ///< draw a progress line on stderr
};

/// Totals of a run.
struct DetectVideoSummary {
  int frames = 0;         ///< frames processed
  int first_frame = 0;    ///< index of the first one in the video / sequence
  int ball_found = 0;     ///< frames with the ball
  int robots_found = 0;   ///< robot detections over all frames
  double tracking_s = 0;  ///< wall time of prediction + Process + update (no decoding)
};

/// True when `video` is a glob pattern (has *, ? or [) rather than a file name.
bool IsImageGlob(const std::string& video);

/// Runs the tracking. `config` gives the pipeline (its period_s is replaced by the
/// frame period). All outputs are checked before the first frame and written
/// atomically at the end; bad input throws io::ConfigError naming the option or file.
DetectVideoSummary DetectVideo(const DetectVideoOptions& options, vision::VisionConfig config,
                               const vision::Calibration& calib);

}  // namespace sb::tools
