#pragma once
// Seeded region growing (section 2.1, step 3): seeds on a grid inside a window,
// each seed that hits a wanted colour class grows its 4-connected region of
// that class. Regions may grow beyond the window, so a blob straddling the
// window edge is measured whole instead of clipped.

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "common/tile_mask.h"
#include "vision/colors.h"

namespace sb::vision {

/// One grown region with its moments.
struct Blob {
  ColorClass color = kNoClass;  ///< class of every pixel in it
  int area = 0;                 ///< pixels
  cv::Point2d centroid;         ///< sub-pixel mean of the pixel centres
  double var_major = 0;         ///< largest eigenvalue of the covariance, px^2
  double var_minor = 0;         ///< smallest eigenvalue of the covariance, px^2
  double major_angle = 0;       ///< direction of the major axis, rad (image frame)
  cv::Rect bbox;                ///< bounding box
  bool capped = false;          ///< growth stopped at the area cap (too big)
};

/// Bit of a ColorClass in a class mask.
constexpr unsigned ClassBit(ColorClass c) { return 1u << static_cast<unsigned>(c); }

/// Region grower over one frame; remembers the frame's blobs so overlapping
/// windows never grow a region twice.
class BlobFinder {
 public:
  /// Starts a new frame (the image and mask must outlive the following Find
  /// calls). Pixels outside `valid` (null: none) are never classified: a seed
  /// or growth step that needs one marks the frame incomplete() instead.
  void Begin(const cv::Mat& bgr, const ColorTable* table, const TileMask* valid = nullptr);

  /// True when a Find since Begin needed a pixel outside the valid tiles.
  bool incomplete() const { return incomplete_; }

  /// Seeds every `step` pixels inside `window` (clipped to the image); grows
  /// regions of the classes in `class_mask` with at most `max_area` pixels.
  /// Returns the indices (into blobs()) of every blob a seed hit, new or old.
  std::vector<int> Find(cv::Rect window, double step, unsigned class_mask, int max_area);

  /// Every blob grown in this frame.
  const std::vector<Blob>& blobs() const { return blobs_; }

  /// Centres of the blob's boundary pixels (in the blob, with a 4-neighbour
  /// outside it or outside the image).
  std::vector<cv::Point2f> Boundary(int index) const;

  /// Pixels classified by seeds or growth in this frame (work measure).
  std::int64_t pixels_touched() const { return touched_; }

 private:
  int Grow(int x, int y, ColorClass c, int max_area);  // returns the new blob index

  // label_[i] - base_ is the index of the blob pixel i belongs to in this
  // frame when label_[i] >= base_; base_ moves past every label handed out,
  // so a new frame needs no clearing (one read tells "seen" and "whose").
  bool Owned(std::size_t i) const { return label_[i] >= base_; }

  const cv::Mat* bgr_ = nullptr;
  const ColorTable* table_ = nullptr;
  const TileMask* valid_ = nullptr;  ///< null: every pixel valid
  bool incomplete_ = false;
  std::uint32_t base_ = 1;
  std::vector<std::uint32_t> label_;
  std::vector<cv::Point> stack_;
  std::vector<Blob> blobs_;
  std::int64_t touched_ = 0;
};

}  // namespace sb::vision
