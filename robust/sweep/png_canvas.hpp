#pragma once
// gsm.png's own renderer: anti-aliased shapes composited back to front onto a white square, written as PNG. Drawn
// here rather than by rsvg-convert from gsm.svg, which spent 0.6 s of rockerarm's 4 s on one core after the sweep,
// most of it per SVG element whatever its size.
#include <array>
#include <string>
#include <vector>

namespace gsm::sweep {

using ScreenPoint = std::array<double, 2>;

// Rows [begin, end) of the canvas: a draw call touches only these, so that two threads drawing the same shapes into
// disjoint row bands give the picture one thread draws.
struct PixelRows {
  int begin = 0;
  int end = 1 << 30;
};

class PngCanvas {
 public:
  explicit PngCanvas(int size);  // size x size pixels, white

  // The union of `triangles` (three points each) in `rgb` at `opacity`, each grown by `outline` pixels on every side:
  // the SVG stroke of width 2 * outline in the fill's own colour.
  void fill(const std::vector<ScreenPoint>& triangles, const std::array<int, 3>& rgb, double opacity,
            double outline = 0, PixelRows rows = {});
  // A segment `width` pixels wide with butt ends.
  void line(const ScreenPoint& a, const ScreenPoint& b, double width, const std::array<int, 3>& rgb,
            PixelRows rows = {});

  std::string png() const;  // 8-bit RGB

 private:
  int size_;
  std::vector<float> rgb_;  // row-major, three channels in [0, 255]
};

}  // namespace gsm::sweep
