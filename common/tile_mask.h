#pragma once
// Which 8 x 8 tiles of an image hold valid pixels. A windowed camera frame fills
// only some tiles; the vision checks every pixel it reads against the mask, so a
// read outside them is detected instead of seeing stale bytes.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace sb {

/// Tiles of an image marked valid; an empty mask means the whole image is valid.
class TileMask {
 public:
  /// Tile side in pixels (a power of two: pixel -> tile is a shift).
  static constexpr int kShift = 3;
  /// Tile side in pixels.
  static constexpr int kTile = 1 << kShift;

  /// An empty mask (everything valid).
  TileMask() = default;
  /// No tile valid yet, for an image of width x height pixels.
  TileMask(int width, int height)
      : cols_((width + kTile - 1) >> kShift),
        rows_((height + kTile - 1) >> kShift),
        on_(static_cast<std::size_t>(cols_) * rows_, 0) {}

  /// True when every pixel is valid (no mask).
  bool all() const { return on_.empty(); }
  /// Marks every tile meeting pixels [x0, x1) x [y0, y1) (clipped to the image).
  void Add(int x0, int y0, int x1, int y1) {
    const int c0 = std::max(0, x0) >> kShift, r0 = std::max(0, y0) >> kShift;
    const int c1 = std::min(cols_, ((x1 - 1) >> kShift) + 1);
    const int r1 = std::min(rows_, ((y1 - 1) >> kShift) + 1);
    for (int r = r0; r < r1; ++r) {
      for (int c = c0; c < c1; ++c) on_[static_cast<std::size_t>(r) * cols_ + c] = 1;
    }
  }
  /// True when any tile meeting pixels [x0, x1) x [y0, y1) is valid.
  bool Any(int x0, int y0, int x1, int y1) const {
    if (all()) return true;
    const int c0 = std::max(0, x0) >> kShift, r0 = std::max(0, y0) >> kShift;
    const int c1 = std::min(cols_, ((x1 - 1) >> kShift) + 1);
    const int r1 = std::min(rows_, ((y1 - 1) >> kShift) + 1);
    for (int r = r0; r < r1; ++r) {
      for (int c = c0; c < c1; ++c) {
        if (on_[static_cast<std::size_t>(r) * cols_ + c]) return true;
      }
    }
    return false;
  }
  /// True when pixel (x, y) (inside the image) is valid.
  bool Covers(int x, int y) const {
    return all() || on_[static_cast<std::size_t>(y >> kShift) * cols_ + (x >> kShift)] != 0;
  }
  /// Tile (c, r) valid (mask not empty).
  bool Tile(int c, int r) const { return on_[static_cast<std::size_t>(r) * cols_ + c] != 0; }
  /// Columns of tiles.
  int cols() const { return cols_; }
  /// Rows of tiles.
  int rows() const { return rows_; }
  /// Number of valid tiles.
  int count() const { return static_cast<int>(std::count(on_.begin(), on_.end(), 1)); }

 private:
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint8_t> on_;
};

}  // namespace sb
