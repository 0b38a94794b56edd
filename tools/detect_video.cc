#include "tools/detect_video.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "bench/progress.h"
#include "codec/codec.h"
#include "common/types.h"
#include "io/files.h"
#include "report/video.h"
#include "vision/pipeline.h"

namespace sb::tools {
namespace {

namespace fs = std::filesystem;

std::string SizeText(cv::Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// Frames from a video file or from a sorted list of image files.
class FrameSource {
 public:
  FrameSource(const std::string& video, const std::string& calib, cv::Size expected)
      : video_(video), calib_(calib), expected_(expected) {
    if (IsImageGlob(video)) {
      try {
        cv::glob(video, files_, /*recursive=*/false);
      } catch (const cv::Exception&) {
        files_.clear();  // a missing folder: no match, said below
      }
      if (files_.empty()) throw io::ConfigError("--video '" + video + "': no file matches");
      std::sort(files_.begin(), files_.end());
      return;
    }
    std::error_code ec;
    if (!fs::exists(video, ec)) throw io::ConfigError("--video " + video + ": no such file");
    if (!fs::is_regular_file(video, ec)) {
      throw io::ConfigError("--video " + video + ": not a regular file");
    }
    if (!std::ifstream(video).good()) throw io::ConfigError("--video " + video + ": cannot read");
    // ffmpeg only: the default backend list would also read "%d" file patterns.
    if (!cap_.Open(video, codec::Backend::kFfmpeg)) {
      throw io::ConfigError("--video " + video + ": not a video this OpenCV build can decode");
    }
  }

  bool is_sequence() const { return !files_.empty(); }
  const std::vector<std::string>& files() const { return files_; }
  /// Frames per second stored in the video (0 when none, or for a sequence).
  double fps() const {
    const double f = is_sequence() ? 0.0 : cap_.Get(codec::VideoProp::kFps);
    return std::isfinite(f) && f > 0 ? f : 0.0;
  }
  /// Frame count the container claims (may be approximate), -1 when unknown.
  int count() const {
    if (is_sequence()) return static_cast<int>(files_.size());
    const double n = cap_.Get(codec::VideoProp::kFrameCount);
    return std::isfinite(n) && n > 0 ? static_cast<int>(n) : -1;
  }

  /// Skips `n` frames; false when the input ends first.
  bool Skip(int n) {
    for (; n > 0; --n, ++next_) {
      if (is_sequence() ? next_ >= static_cast<int>(files_.size()) : !cap_.Grab()) return false;
    }
    return true;
  }

  /// The next frame, or false at the end. Throws ConfigError for an unreadable
  /// image or a frame of the wrong size.
  bool Next(cv::Mat* out) {
    if (is_sequence()) {
      if (next_ >= static_cast<int>(files_.size())) return false;
      *out = io::ReadCameraImage(files_[next_], expected_);
      ++next_;
      return true;
    }
    if (!cap_.Read(out) || out->empty()) return false;
    // Our own overlay video: marks, labels and a legend strip drawn over the frames.
    if (report::HasOverlayTag(*out)) {
      throw io::ConfigError("--video " + video_ +
                            ": this is an overlay video (match --record): record with "
                            "`--record-raw`");
    }
    if (out->size() != expected_ || out->type() != CV_8UC3) {
      throw io::ConfigError("--video " + video_ + ": frame " + std::to_string(next_) + " is " +
                            SizeText(out->size()) + ", the calibration " + calib_ + " is for " +
                            SizeText(expected_));
    }
    ++next_;
    return true;
  }

 private:
  std::string video_, calib_;
  cv::Size expected_;
  std::vector<std::string> files_;
  codec::VideoReader cap_;
  int next_ = 0;
};

// A temporary output removed unless committed (no partial files on any error).
struct TempFile {
  explicit TempFile(std::string target) : path(std::move(target)), tmp(io::TempPathFor(path)) {}
  ~TempFile() {
    if (!committed) std::remove(tmp.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  void Commit() {
    io::CommitTemp(tmp, path);
    committed = true;
  }
  std::string path, tmp;
  bool committed = false;
};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string CsvHeader() {
  std::string h = "frame,time_s,ball_found,ball_x,ball_y,ball_full_frame,pred_x,pred_y";
  for (int i = 0; i < kNumRobots; ++i) {
    const std::string n = std::string(TeamName(RobotAt(i).team)) + std::to_string(RobotAt(i).id);
    h += "," + n + "_found," + n + "_x," + n + "_y," + n + "_theta";
  }
  return h + "\n";
}

}  // namespace

bool IsImageGlob(const std::string& video) {
  return video.find_first_of("*?[") != std::string::npos;
}

DetectVideoSummary DetectVideo(const DetectVideoOptions& o, vision::VisionConfig config,
                               const vision::Calibration& calib) {
  const cv::Size size = calib.image_size();
  FrameSource source(o.video, o.calib, size);

  // Outputs: checked against every input before the first frame.
  std::vector<std::string> inputs = o.other_inputs;
  inputs.push_back(o.calib);
  if (source.is_sequence()) {
    inputs.insert(inputs.end(), source.files().begin(), source.files().end());
  } else {
    inputs.push_back(o.video);
  }
  io::CheckOutputPath("--csv", o.csv, inputs);
  io::CheckOutputPath("--overlay", o.overlay, inputs);
  io::CheckDistinctOutputs({{"--csv", o.csv}, {"--overlay", o.overlay}});
  if (!o.overlay.empty() && fs::path(o.overlay).extension() != ".avi") {
    throw io::ConfigError("--overlay " + o.overlay +
                          ": needs a .avi file name (MJPG) with --video");
  }

  double period_s = 0.035;  // an image sequence without --period: the match loop's T
  if (o.period_s) {
    period_s = *o.period_s;
  } else if (!source.is_sequence()) {
    if (source.fps() <= 0) {
      throw io::ConfigError("--video " + o.video + ": the file gives no frame rate; set --period");
    }
    period_s = 1.0 / source.fps();
  }
  config.period_s = period_s;
  std::optional<vision::VisionPipeline> built;
  try {
    built.emplace(config, calib);
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(o.calib + ": " + e.what());
  }
  vision::VisionPipeline& pipeline = *built;
  predict::PredictorConfig pc;
  pc.ball = config.ball;
  const std::unique_ptr<predict::BallPredictor> predictor =
      predict::MakeBallPredictor(o.predictor, pc);

  // --start in seconds, rounded to the nearest frame.
  const double first_frame = std::round(o.start_s / period_s);
  const int first = static_cast<int>(std::min(first_frame, 2e9));
  if (first_frame > 2e9 || !source.Skip(first)) {
    throw io::ConfigError("--start " + Short(o.start_s) + ": past the end of " + o.video);
  }

  std::unique_ptr<TempFile> overlay_file;
  codec::VideoWriter writer;
  if (!o.overlay.empty()) {
    overlay_file = std::make_unique<TempFile>(o.overlay);
    writer.Open(overlay_file->tmp, codec::Fourcc('M', 'J', 'P', 'G'), 1.0 / period_s, size, true);
    if (!writer.IsOpened()) {
      throw io::ConfigError("--overlay " + o.overlay + ": cannot open an MJPG video writer");
    }
  }

  int total = source.count() < 0 ? 0 : std::max(0, source.count() - first);
  if (o.frames) total = total > 0 ? std::min(total, *o.frames) : *o.frames;
  bench::ProgressLine progress(total, "frames", o.progress);

  DetectVideoSummary sum;
  sum.first_frame = first;
  std::ostringstream csv;
  csv << CsvHeader();
  const double ball_z = config.ball.radius_m;
  cv::Mat img;
  using Clock = std::chrono::steady_clock;
  while (!o.frames || sum.frames < *o.frames) {
    if (!source.Next(&img)) break;
    const int index = first + sum.frames;
    const double t = index * period_s;
    // As the match loop: the window goes where the predictor puts the ball now.
    const Clock::time_point t0 = Clock::now();
    std::optional<Vec2> predicted;
    std::optional<cv::Point2d> hint;
    if (predictor->initialized()) {
      predicted = predictor->PredictAt(t).pos;
      hint = calib.WorldToImage({predicted->x, predicted->y, ball_z});
    }
    const vision::Detections d = pipeline.Process(img, t, hint);
    predictor->Update(d.ball.found ? std::optional<Vec2>(d.ball.world) : std::nullopt, t);
    sum.tracking_s += std::chrono::duration<double>(Clock::now() - t0).count();

    ++sum.frames;
    if (d.ball.found) ++sum.ball_found;
    csv << index << "," << Num(t) << "," << (d.ball.found ? 1 : 0) << ","
        << (d.ball.found ? Num(d.ball.world.x) + "," + Num(d.ball.world.y) : ",") << ","
        << (d.ball.fallback ? 1 : 0) << ","
        << (predicted ? Num(predicted->x) + "," + Num(predicted->y) : ",");
    for (const vision::RobotDetection& r : d.robots) {
      if (r.found) {
        ++sum.robots_found;
        csv << ",1," << Num(r.pose.x) << "," << Num(r.pose.y) << "," << Num(r.pose.theta);
      } else {
        csv << ",0,,,";
      }
    }
    csv << "\n";
    if (writer.IsOpened()) {
      pipeline.DrawOverlay(img, d);
      if (hint) cv::circle(img, *hint, 4, cv::Scalar(255, 0, 255), 1, cv::LINE_AA);
      writer.Write(img);
    }
    if (progress.enabled()) {
      char note[48];
      std::snprintf(note, sizeof note, "%.0f fps tracking", sum.frames / sum.tracking_s);
      progress.Tick(note);
    }
  }
  progress.Finish();
  if (sum.frames == 0) {
    throw io::ConfigError("--video " + o.video + ": no frame could be decoded" +
                          (first > 0 ? " after --start " + Short(o.start_s) : std::string()));
  }
  // Both outputs complete in their temporaries before either is renamed into place.
  std::unique_ptr<TempFile> csv_file;
  if (!o.csv.empty()) {
    csv_file = std::make_unique<TempFile>(o.csv);
    std::ofstream out(csv_file->tmp, std::ios::binary);
    out << csv.str();
    out.flush();
    if (!out) throw io::ConfigError("--csv " + o.csv + ": write failed");
  }
  if (writer.IsOpened()) writer.Release();
  if (overlay_file) overlay_file->Commit();
  if (csv_file) csv_file->Commit();
  return sum;
}

}  // namespace sb::tools
