#include "report/labels.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace sb::report {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

}  // namespace

cv::Rect TextBox(const std::string& text, cv::Point org, const TextStyle& style) {
  int baseline = 0;
  const cv::Size s = cv::getTextSize(text, kFont, style.scale, style.thickness, &baseline);
  return {org.x - 1, org.y - s.height - 1, s.width + 2, s.height + baseline + 2};
}

bool TextLayer::Free(const cv::Rect& r) const {
  if ((r & bounds_) != r) return false;
  for (const cv::Rect& b : boxes_) {
    if ((r & b).area() > 0) return false;
  }
  for (const cv::Rect& b : reserved_) {
    if ((r & b).area() > 0) return false;
  }
  return true;
}

void TextLayer::Draw(cv::Mat& img, const std::string& text, cv::Point org, const cv::Rect& box,
                     const TextStyle& style) {
  if (style.backdrop) cv::rectangle(img, box, *style.backdrop, cv::FILLED);
  cv::putText(img, text, org, kFont, style.scale, style.color, style.thickness, cv::LINE_AA);
  boxes_.push_back(box);
}

cv::Rect TextLayer::Fixed(cv::Mat& img, const std::string& text, cv::Point org,
                          const TextStyle& style) {
  const cv::Rect box = TextBox(text, org, style);
  Draw(img, text, org, box, style);
  return box;
}

std::optional<cv::Rect> TextLayer::At(cv::Mat& img, const std::string& text, cv::Point org,
                                      const TextStyle& style) {
  const cv::Rect box = TextBox(text, org, style);
  if (Free(box)) {
    Draw(img, text, org, box, style);
    return box;
  }
  return Near(img, text, {box.x + box.width / 2, box.y + box.height / 2}, style);
}

std::optional<cv::Rect> TextLayer::Near(cv::Mat& img, const std::string& text, cv::Point anchor,
                                        const TextStyle& style) {
  const cv::Rect at0 = TextBox(text, {0, 0}, style);  // box for a baseline at the origin
  const int w = at0.width, h = at0.height;
  // The box's top-left for a position; the origin follows from at0.
  auto org_of = [&](cv::Point top_left) { return top_left - at0.tl(); };
  // Rings of 8 positions around the anchor (right and above first, as labels are read).
  std::vector<cv::Point> tries;
  for (int ring = 0; ring < 6; ++ring) {
    const int d = 6 + ring * (h + 2);
    tries.insert(tries.end(), {{anchor.x + d, anchor.y - d - h},
                               {anchor.x + d, anchor.y + d},
                               {anchor.x - d - w, anchor.y - d - h},
                               {anchor.x - d - w, anchor.y + d},
                               {anchor.x - w / 2, anchor.y - d - h},
                               {anchor.x - w / 2, anchor.y + d},
                               {anchor.x + d, anchor.y - h / 2},
                               {anchor.x - d - w, anchor.y - h / 2}});
  }
  std::optional<cv::Point> best;
  for (std::size_t k = 0; k < tries.size() && !best; ++k) {
    if (Free({tries[k], cv::Size(w, h)})) best = tries[k];
  }
  if (!best) {
    // Crowded: the free place nearest the anchor anywhere in the bounds.
    double best_d = 1e300;
    for (int y = bounds_.y; y + h <= bounds_.y + bounds_.height; y += std::max(2, h / 2)) {
      for (int x = bounds_.x; x + w <= bounds_.x + bounds_.width; x += std::max(2, h / 2)) {
        const cv::Rect r({x, y}, cv::Size(w, h));
        const double d = std::hypot(x + 0.5 * w - anchor.x, y + 0.5 * h - anchor.y);
        if (d < best_d && Free(r)) best_d = d, best = r.tl();
      }
    }
  }
  if (!best) return std::nullopt;
  const cv::Rect box(*best, cv::Size(w, h));
  const cv::Point centre(box.x + w / 2, box.y + h / 2);
  if (std::hypot(centre.x - anchor.x, centre.y - anchor.y) > 2.5 * h + 0.5 * w) {
    // Moved far: a leader to the box edge nearest the anchor.
    const cv::Point edge(std::clamp(anchor.x, box.x, box.x + w - 1),
                         std::clamp(anchor.y, box.y, box.y + h - 1));
    cv::line(img, anchor, edge, style.color, 1, cv::LINE_AA);
  }
  Draw(img, text, org_of(box.tl()), box, style);
  return box;
}

bool AnyOverlap(const std::vector<cv::Rect>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      if ((boxes[i] & boxes[j]).area() > 0) return true;
    }
  }
  return false;
}

}  // namespace sb::report
