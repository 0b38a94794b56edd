#include "vision/blobs.h"

#include <algorithm>
#include <cmath>

namespace sb::vision {

void BlobFinder::Begin(const cv::Mat& bgr, const ColorTable* table, const TileMask* valid) {
  CV_Assert(bgr.type() == CV_8UC3 && table != nullptr);
  bgr_ = &bgr;
  table_ = table;
  valid_ = valid && !valid->all() ? valid : nullptr;
  incomplete_ = false;
  const std::size_t n = static_cast<std::size_t>(bgr.rows) * static_cast<std::size_t>(bgr.cols);
  const std::uint64_t next = static_cast<std::uint64_t>(base_) + blobs_.size() + 1;
  if (label_.size() != n || next + n >= 0xffffffffull) {
    label_.assign(n, 0);  // first frame, new size, or labels about to wrap
    base_ = 1;
  } else {
    base_ = static_cast<std::uint32_t>(next);
  }
  blobs_.clear();
  touched_ = 0;
}

std::vector<int> BlobFinder::Find(cv::Rect window, double step, unsigned class_mask, int max_area) {
  std::vector<int> hit;
  window &= cv::Rect(0, 0, bgr_->cols, bgr_->rows);
  if (window.empty()) return hit;
  step = std::max(1.0, step);
  const std::size_t cols = static_cast<std::size_t>(bgr_->cols);
  // Seeds at the centres of step x step blocks (step 3 of the paper).
  std::vector<int> xs;
  for (double fx = window.x + 0.5 * step; fx < window.x + window.width; fx += step) {
    xs.push_back(static_cast<int>(fx));
  }
  for (double fy = window.y + 0.5 * step; fy < window.y + window.height; fy += step) {
    const int y = static_cast<int>(fy);
    const std::uint8_t* row = bgr_->ptr<std::uint8_t>(y);
    const std::uint32_t* lab = &label_[static_cast<std::size_t>(y) * cols];
    touched_ += static_cast<std::int64_t>(xs.size());
    for (const int x : xs) {
      if (valid_ && !valid_->Covers(x, y)) {
        incomplete_ = true;
        continue;
      }
      const ColorClass c = table_->Classify(row + 3 * x);
      if (c == kNoClass || !(class_mask & ClassBit(c))) continue;
      const int b = lab[x] >= base_ ? static_cast<int>(lab[x] - base_) : Grow(x, y, c, max_area);
      if (std::find(hit.begin(), hit.end(), b) == hit.end()) hit.push_back(b);
    }
  }
  return hit;
}

std::vector<cv::Point2f> BlobFinder::Boundary(int index) const {
  std::vector<cv::Point2f> out;
  const Blob& b = blobs_[index];
  const int cols = bgr_->cols, rows = bgr_->rows;
  const std::uint32_t want = base_ + static_cast<std::uint32_t>(index);
  auto in = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= cols || y >= rows) return false;
    return label_[static_cast<std::size_t>(y) * cols + x] == want;
  };
  for (int y = b.bbox.y; y < b.bbox.y + b.bbox.height; ++y) {
    for (int x = b.bbox.x; x < b.bbox.x + b.bbox.width; ++x) {
      if (!in(x, y)) continue;
      if (!in(x - 1, y) || !in(x + 1, y) || !in(x, y - 1) || !in(x, y + 1)) {
        out.emplace_back(static_cast<float>(x), static_cast<float>(y));
      }
    }
  }
  return out;
}

int BlobFinder::Grow(int x0, int y0, ColorClass c, int max_area) {
  const int cols = bgr_->cols, rows = bgr_->rows;
  const int index = static_cast<int>(blobs_.size());
  const std::uint32_t mine = base_ + static_cast<std::uint32_t>(index);
  const std::uint8_t* data = bgr_->data;
  const std::size_t step = bgr_->step[0];
  // Moments relative to the seed keep the sums small.
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int area = 0, xmin = x0, xmax = x0, ymin = y0, ymax = y0;
  bool capped = false;
  stack_.clear();
  label_[static_cast<std::size_t>(y0) * cols + x0] = mine;
  stack_.emplace_back(x0, y0);
  // Claims neighbour (x, y) when it is of the class and nobody's yet.
  auto visit = [&](int x, int y) {
    const std::size_t j = static_cast<std::size_t>(y) * cols + x;
    if (label_[j] >= base_) return;
    if (valid_ && !valid_->Covers(x, y)) {
      incomplete_ = true;
      return;
    }
    ++touched_;
    if (table_->Classify(data + static_cast<std::size_t>(y) * step + 3 * x) != c) return;
    label_[j] = mine;
    stack_.emplace_back(x, y);
  };
  while (!stack_.empty()) {
    const cv::Point p = stack_.back();
    stack_.pop_back();
    ++area;
    const double dx = p.x - x0, dy = p.y - y0;
    sx += dx;
    sy += dy;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
    if (area + static_cast<int>(stack_.size()) >= max_area) {
      capped = true;
      continue;  // drain the stack without growing further
    }
    if (p.x > 0) visit(p.x - 1, p.y);
    if (p.x + 1 < cols) visit(p.x + 1, p.y);
    if (p.y > 0) visit(p.x, p.y - 1);
    if (p.y + 1 < rows) visit(p.x, p.y + 1);
  }
  Blob b;
  b.color = c;
  b.area = area;
  b.capped = capped;
  const double mx = sx / area, my = sy / area;
  b.centroid = {x0 + mx, y0 + my};
  const double cxx = sxx / area - mx * mx, cyy = syy / area - my * my, cxy = sxy / area - mx * my;
  const double tr = 0.5 * (cxx + cyy);
  const double disc = std::sqrt(std::max(0.0, 0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy));
  b.var_major = tr + disc;
  b.var_minor = std::max(0.0, tr - disc);
  b.major_angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  b.bbox = cv::Rect(xmin, ymin, xmax - xmin + 1, ymax - ymin + 1);
  blobs_.push_back(b);
  return index;
}

}  // namespace sb::vision
