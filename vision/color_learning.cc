#include "vision/color_learning.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace sb::vision {
namespace {

struct Hsv {
  int h, s, v;
  cv::Vec3b bgr;
};

// Smallest arc of the hue circle (0..180) holding every hue: the complement of
// the largest gap between neighbouring hues.
void HueArc(std::vector<int> hues, int* lo, int* hi) {
  std::sort(hues.begin(), hues.end());
  hues.erase(std::unique(hues.begin(), hues.end()), hues.end());
  int best_gap = -1, best_at = 0;
  for (size_t i = 0; i < hues.size(); ++i) {
    const int next = i + 1 < hues.size() ? hues[i + 1] : hues[0] + 180;
    if (next - hues[i] > best_gap) {
      best_gap = next - hues[i];
      best_at = static_cast<int>(i);
    }
  }
  *hi = hues[static_cast<size_t>(best_at)];
  *lo = hues[(static_cast<size_t>(best_at) + 1) % hues.size()];
}

int ArcWidth(int lo, int hi) { return lo <= hi ? hi - lo : hi + 180 - lo; }

// Overlap of two hue arcs (in hue steps), wrapping allowed.
int ArcOverlap(const HsvRange& a, const HsvRange& b) {
  int n = 0;
  for (int h = 0; h < 180; ++h) {
    const bool in_a =
        a.h_min <= a.h_max ? (h >= a.h_min && h <= a.h_max) : (h >= a.h_min || h <= a.h_max);
    const bool in_b =
        b.h_min <= b.h_max ? (h >= b.h_min && h <= b.h_max) : (h >= b.h_min || h <= b.h_max);
    n += in_a && in_b;
  }
  return n;
}

double Volume(const HsvRange& r) {
  return (ArcWidth(r.h_min, r.h_max) + 1.0) * (r.s_max - r.s_min + 1.0) * (r.v_max - r.v_min + 1.0);
}

}  // namespace

std::vector<std::string> SamplingWarnings(const LearnedClass& l) {
  std::vector<std::string> out;
  if (l.pixels < kMinClassSamples) {
    out.push_back("only " + std::to_string(l.pixels) + " '" + l.name + "' samples (fewer than " +
                  std::to_string(kMinClassSamples) + "): its spread is guessed from few pixels");
  }
  if (l.span_x_px < kMinSampleSpanPx || l.span_y_px < kMinSampleSpanPx) {
    out.push_back("the '" + l.name + "' samples span " + std::to_string(l.span_x_px) + " x " +
                  std::to_string(l.span_y_px) + " px (less than " +
                  std::to_string(kMinSampleSpanPx) +
                  " px across): sample more of the shape, not one spot");
  }
  return out;
}

ColorLearning LearnColorClasses(const cv::Mat& bgr, const std::vector<ClassSamples>& samples,
                                const ColorClasses& base, LearnedModel model) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("colors: the image must be an 8-bit colour image");
  }
  ColorLearning out;
  out.classes = base;
  std::vector<std::vector<Hsv>> pixels(samples.size());
  for (size_t k = 0; k < samples.size(); ++k) {
    const ClassSamples& cs = samples[k];
    for (size_t j = 0; j < k; ++j) {
      if (samples[j].name == cs.name) {
        throw std::invalid_argument("colors: class '" + cs.name + "' sampled twice");
      }
    }
    for (const cv::Rect& r : cs.areas) {
      if (r.width <= 0 || r.height <= 0 || (r & cv::Rect({0, 0}, bgr.size())) != r) {
        throw std::invalid_argument("colors: a sample of '" + cs.name + "' lies off the " +
                                    std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                    " image");
      }
      for (int y = r.y; y < r.y + r.height; ++y) {
        for (int x = r.x; x < r.x + r.width; ++x) {
          const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
          Hsv s{0, 0, 0, p};
          BgrToHsv(p[0], p[1], p[2], &s.h, &s.s, &s.v);
          pixels[k].push_back(s);
        }
      }
    }
    if (pixels[k].empty())
      throw std::invalid_argument("colors: class '" + cs.name + "': no samples");
    std::vector<int> hues, sats, vals;
    for (const Hsv& s : pixels[k]) {
      hues.push_back(s.h);
      sats.push_back(s.s);
      vals.push_back(s.v);
    }
    HsvRange r;
    int lo = 0, hi = 0;
    HueArc(hues, &lo, &hi);
    // Margins: a few samples miss the tails of the spread (noise, vignetting,
    // blur at shape edges); hue is the most stable channel, value the least.
    const int width = ArcWidth(lo, hi);
    const int mh = std::max(4, width / 4);
    if (width + 2 * mh >= 179) {
      r.h_min = 0;
      r.h_max = 180;
    } else {
      r.h_min = (lo - mh + 180) % 180;
      r.h_max = (hi + mh) % 180;
    }
    const auto [smin, smax] = std::minmax_element(sats.begin(), sats.end());
    const auto [vmin, vmax] = std::minmax_element(vals.begin(), vals.end());
    const int ms = std::max(25, (*smax - *smin) * 3 / 10);
    const int mv = std::max(40, (*vmax - *vmin) / 2);
    r.s_min = std::max(0, *smin - ms);
    r.s_max = std::min(255, *smax + ms);
    r.v_min = std::max(0, *vmin - mv);
    r.v_max = 255;  // brighter than any sample is still the colour
    if (model == LearnedModel::kBox) {
      out.classes.Set(cs.name, {r});
    } else {
      ColorSampleModel m;
      for (const Hsv& p : pixels[k]) {
        if (std::find(m.samples.begin(), m.samples.end(), p.bgr) == m.samples.end() &&
            m.samples.size() < 4096) {
          m.samples.push_back(p.bgr);
        }
      }
      out.classes.SetModel(cs.name, std::move(m));
    }
    int x0 = bgr.cols, y0 = bgr.rows, x1 = -1, y1 = -1;
    for (const cv::Rect& a : cs.areas) {
      x0 = std::min(x0, a.x);
      y0 = std::min(y0, a.y);
      x1 = std::max(x1, a.x + a.width - 1);
      y1 = std::max(y1, a.y + a.height - 1);
    }
    out.learned.push_back(
        {cs.name, r, static_cast<int>(pixels[k].size()), 0, "", 0, x1 - x0 + 1, y1 - y0 + 1});
  }
  out.classes.Validate();
  // Separability: every sample through the table (earlier classes win overlaps).
  const ColorTable table(out.classes);
  for (size_t k = 0; k < samples.size(); ++k) {
    LearnedClass& l = out.learned[k];
    const ColorClass self = out.classes.Find(l.name);
    std::map<ColorClass, int> other;
    for (const Hsv& s : pixels[k]) {
      const ColorClass got = table.Classify(s.bgr.val);
      if (got == self) {
        ++l.as_self;
      } else {
        ++other[got];
      }
    }
    for (const auto& [c, n] : other) {
      if (n > l.as_confused) {
        l.as_confused = n;
        l.confused = out.classes.Name(c);
      }
    }
  }
  // Box overlaps (a sample model's separability is its samples' classification above).
  for (size_t a = 0; model == LearnedModel::kBox && a < samples.size(); ++a) {
    for (size_t b = a + 1; b < samples.size(); ++b) {
      const HsvRange& ra = out.learned[a].range;
      const HsvRange& rb = out.learned[b].range;
      const int dh = ArcOverlap(ra, rb);
      const int ds = std::min(ra.s_max, rb.s_max) - std::max(ra.s_min, rb.s_min) + 1;
      const int dv = std::min(ra.v_max, rb.v_max) - std::max(ra.v_min, rb.v_min) + 1;
      if (dh <= 0 || ds <= 0 || dv <= 0) continue;
      ClassOverlap o{out.learned[a].name, out.learned[b].name, 0, 0, 0};
      o.shared = 1.0 * dh * ds * dv / std::min(Volume(ra), Volume(rb));
      for (const Hsv& s : pixels[a]) o.a_in_b += rb.Contains(s.h, s.s, s.v);
      for (const Hsv& s : pixels[b]) o.b_in_a += ra.Contains(s.h, s.s, s.v);
      out.overlaps.push_back(o);
    }
  }
  return out;
}

}  // namespace sb::vision
