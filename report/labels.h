#pragma once
// Text labels that never cover one another: every text a picture draws goes
// through one TextLayer, which keeps the box of each; a label placed near an
// anchor tries positions around it, nearest first, and takes the first that
// touches no box already drawn (or reserved), so overlaps cannot happen by
// construction. The boxes are kept for the tests to check exactly that.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace sb::report {

/// Font of a text (OpenCV Hershey).
struct TextStyle {
  double scale = 0.45;                 ///< cv::putText fontScale
  int thickness = 1;                   ///< stroke
  cv::Scalar color{230, 230, 230};     ///< BGR
  std::optional<cv::Scalar> backdrop;  ///< filled box behind the text (readability)
};

/// The box `text` covers when cv::putText draws it with its baseline at `org`
/// (descenders and a 1 px margin included).
cv::Rect TextBox(const std::string& text, cv::Point org, const TextStyle& style);

/// Draws texts into one image and remembers where each went.
class TextLayer {
 public:
  /// Texts stay inside `bounds` (usually the whole image).
  explicit TextLayer(cv::Rect bounds) : bounds_(bounds) {}

  /// Keeps `r` free of labels placed later (a legend swatch, a panel's title bar).
  void Reserve(const cv::Rect& r) { reserved_.push_back(r); }
  /// Draws `text` with its baseline at `org` (titles, legends: the caller lays
  /// those out) and returns its box.
  cv::Rect Fixed(cv::Mat& img, const std::string& text, cv::Point org, const TextStyle& style);
  /// Draws `text` near `anchor` where it covers no text or reserved box, inside
  /// the bounds; a thin leader line joins it to the anchor when it had to move
  /// away. Returns its box, or nothing (not drawn) when no free place exists.
  std::optional<cv::Rect> Near(cv::Mat& img, const std::string& text, cv::Point anchor,
                               const TextStyle& style);
  /// Draws `text` with its baseline at `org` when that place is free, else as Near()
  /// around the middle of that box (ids on robots, which may touch).
  std::optional<cv::Rect> At(cv::Mat& img, const std::string& text, cv::Point org,
                             const TextStyle& style);
  /// Every text box drawn, in order.
  const std::vector<cv::Rect>& boxes() const { return boxes_; }

 private:
  bool Free(const cv::Rect& r) const;
  void Draw(cv::Mat& img, const std::string& text, cv::Point org, const cv::Rect& box,
            const TextStyle& style);

  cv::Rect bounds_;
  std::vector<cv::Rect> boxes_, reserved_;
};

/// True when two of `boxes` share a pixel (what the tests assert never happens).
bool AnyOverlap(const std::vector<cv::Rect>& boxes);

}  // namespace sb::report
