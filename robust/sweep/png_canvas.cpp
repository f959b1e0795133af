#include "robust/sweep/png_canvas.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace gsm::sweep {
namespace {

// A convex polygon of positive area (cross(p[k + 1] - p[k], p[k + 2] - p[k]) > 0), as covered by one fill.
struct Convex {
  std::array<ScreenPoint, 6> p;
  int n = 0;
  void add(const ScreenPoint& q) { p[static_cast<std::size_t>(n++)] = q; }
};

double cross(const ScreenPoint& o, const ScreenPoint& a, const ScreenPoint& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// The rectangle around segment pq reaching `half` to either side of it, ends flush with p and q.
Convex band(const ScreenPoint& p, const ScreenPoint& q, double half) {
  Convex out;
  const double dx = q[0] - p[0], dy = q[1] - p[1], length = std::hypot(dx, dy);
  if (length == 0 || half <= 0) return out;
  const double nx = dy / length * half, ny = -dx / length * half;
  for (const ScreenPoint& v : {ScreenPoint{p[0] + nx, p[1] + ny}, ScreenPoint{q[0] + nx, q[1] + ny},
                               ScreenPoint{q[0] - nx, q[1] - ny}, ScreenPoint{p[0] - nx, p[1] - ny}})
    out.add(v);
  if (cross(out.p[0], out.p[1], out.p[2]) < 0) std::reverse(out.p.begin(), out.p.begin() + 4);
  return out;
}

// Triangle abc filled and stroked `outline` to either side of its edges in the fill's colour, as SVG draws it: the
// stroke's corners mitred, bevelled beyond SVG's default miter limit of 4 (miter length / stroke width). A triangle
// of no area is its stroke alone: its longest side widened, cut flush at its ends (the bevel of a reversal).
Convex grown_triangle(const ScreenPoint& a, ScreenPoint b, ScreenPoint c, double outline) {
  double area = cross(a, b, c);
  if (area < 0) std::swap(b, c), area = -area;
  const ScreenPoint v[3] = {a, b, c};
  if (area < 1e-12) {
    auto length2 = [](const ScreenPoint& p, const ScreenPoint& q) {
      return std::pow(q[0] - p[0], 2) + std::pow(q[1] - p[1], 2);
    };
    int longest = 0;
    for (int k = 1; k < 3; ++k)
      if (length2(v[k], v[(k + 1) % 3]) > length2(v[longest], v[(longest + 1) % 3])) longest = k;
    return band(v[longest], v[(longest + 1) % 3], outline);
  }
  Convex out;
  if (outline <= 0) {
    for (const auto& q : v) out.add(q);
    return out;
  }
  ScreenPoint normal[3];  // outward, of the side from v[k] to v[k + 1]
  for (int k = 0; k < 3; ++k) {
    const ScreenPoint& to = v[(k + 1) % 3];
    const double dx = to[0] - v[k][0], dy = to[1] - v[k][1], length = std::hypot(dx, dy);
    normal[k] = {dy / length, -dx / length};
  }
  for (int k = 0; k < 3; ++k) {
    const ScreenPoint &in = normal[(k + 2) % 3], &on = normal[k];
    const double turn = 1 + in[0] * on[0] + in[1] * on[1];  // 2 sin^2(angle / 2): the miter is outline / sin(angle / 2)
    if (turn >= 2.0 / 16) {
      out.add({v[k][0] + outline * (in[0] + on[0]) / turn, v[k][1] + outline * (in[1] + on[1]) / turn});
    } else {
      out.add({v[k][0] + outline * in[0], v[k][1] + outline * in[1]});
      out.add({v[k][0] + outline * on[0], v[k][1] + outline * on[1]});
    }
  }
  return out;
}

// The part of a convex polygon where nx u + ny v + d >= 0.
int clip(const ScreenPoint* in, int n, ScreenPoint* out, double nx, double ny, double d) {
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const ScreenPoint &p = in[k], &q = in[(k + 1) % n];
    const double dp = nx * p[0] + ny * p[1] + d, dq = nx * q[0] + ny * q[1] + d;
    if (dp >= 0) out[m++] = p;
    if ((dp >= 0) != (dq >= 0)) {
      const double t = dp / (dp - dq);
      out[m++] = {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])};
    }
  }
  return m;
}

// Adds to `coverage` (one value per pixel of the box [x0, x1) x [y0, y1)) the area of each pixel that `shape` covers.
void cover(const Convex& shape, int x0, int x1, int y0, std::vector<float>& coverage) {
  if (shape.n < 3) return;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  double nx[6], ny[6], c[6];  // inward unit normals: nx x + ny y + c is the distance inside side k
  for (int k = 0; k < shape.n; ++k) {
    const ScreenPoint& p = shape.p[static_cast<std::size_t>(k)];
    const ScreenPoint& q = shape.p[static_cast<std::size_t>((k + 1) % shape.n)];
    for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    const double dx = q[0] - p[0], dy = q[1] - p[1], length = std::hypot(dx, dy);
    nx[k] = length > 0 ? -dy / length : 0, ny[k] = length > 0 ? dx / length : 0;
    c[k] = -(nx[k] * p[0] + ny[k] * p[1]);
  }
  const int width = x1 - x0, rows = static_cast<int>(coverage.size()) / width;
  const int xa = std::max(x0, static_cast<int>(std::floor(lo[0])));
  const int xb = std::min(x1, static_cast<int>(std::floor(hi[0])) + 1);
  const int ya = std::max(y0, static_cast<int>(std::floor(lo[1])));
  const int yb = std::min(y0 + rows, static_cast<int>(std::floor(hi[1])) + 1);
  constexpr double half_diagonal = 0.7072;  // from a pixel's centre to its corners, rounded up
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) {
      double centre[6], nearest = INFINITY;
      for (int k = 0; k < shape.n; ++k) {
        centre[k] = nx[k] * (x + 0.5) + ny[k] * (y + 0.5) + c[k];
        nearest = std::min(nearest, centre[k]);
      }
      if (nearest < -half_diagonal) continue;
      float& into = coverage[static_cast<std::size_t>(y - y0) * width + (x - x0)];
      if (nearest >= half_diagonal) {
        into += 1;
        continue;
      }
      // The pixel, in coordinates from its corner, cut by the sides that pass through it.
      ScreenPoint a[12] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, b[12];
      int n = 4;
      for (int k = 0; k < shape.n && n > 0; ++k)
        if (centre[k] < half_diagonal) {
          n = clip(a, n, b, nx[k], ny[k], centre[k] - (nx[k] + ny[k]) / 2);
          std::copy(b, b + n, a);
        }
      double area = 0;
      for (int k = 0; k < n; ++k) area += a[k][0] * a[(k + 1) % n][1] - a[(k + 1) % n][0] * a[k][1];
      into += static_cast<float>(std::fabs(area) / 2);
    }
}

// Paints the union of `pieces` over `image` (size x size, RGB) in `rgb` at `opacity`, each pixel by the area of it
// they cover, summed and capped at the whole pixel: the pieces of one SVG path overlap without painting twice.
void composite(std::vector<float>& image, int size, const std::vector<Convex>& pieces, const std::array<int, 3>& rgb,
               double opacity, PixelRows rows) {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const auto& piece : pieces)
    for (int v = 0; v < piece.n; ++v)
      for (int a = 0; a < 2; ++a) {
        const double q = piece.p[static_cast<std::size_t>(v)][a];
        lo[a] = std::min(lo[a], q), hi[a] = std::max(hi[a], q);
      }
  if (!(lo[0] <= hi[0])) return;
  auto first = [&](double v) { return std::clamp(static_cast<int>(std::floor(v)), 0, size); };
  auto past = [&](double v) { return std::clamp(static_cast<int>(std::floor(v)) + 1, 0, size); };
  const int x0 = first(lo[0]), x1 = past(hi[0]);
  const int y0 = std::max(first(lo[1]), rows.begin), y1 = std::min(past(hi[1]), rows.end);
  if (x0 >= x1 || y0 >= y1) return;
  std::vector<float> coverage(static_cast<std::size_t>(x1 - x0) * (y1 - y0), 0.0f);
  for (const auto& piece : pieces) cover(piece, x0, x1, y0, coverage);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const float covered = coverage[static_cast<std::size_t>(y - y0) * (x1 - x0) + (x - x0)];
      if (covered <= 0) continue;
      const float alpha = static_cast<float>(opacity) * std::min(covered, 1.0f);
      float* pixel = &image[(static_cast<std::size_t>(y) * size + x) * 3];
      for (int c = 0; c < 3; ++c) pixel[c] += (static_cast<float>(rgb[c]) - pixel[c]) * alpha;
    }
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

void put_chunk(std::string& out, const char* type, const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  out += body;
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

PngCanvas::PngCanvas(int size) : size_(size), rgb_(static_cast<std::size_t>(size) * size * 3, 255.0f) {}

void PngCanvas::fill(const std::vector<ScreenPoint>& triangles, const std::array<int, 3>& rgb, double opacity,
                     double outline, PixelRows rows) {
  std::vector<Convex> pieces;
  for (std::size_t k = 0; k + 2 < triangles.size(); k += 3)
    pieces.push_back(grown_triangle(triangles[k], triangles[k + 1], triangles[k + 2], outline));
  composite(rgb_, size_, pieces, rgb, opacity, rows);
}

void PngCanvas::line(const ScreenPoint& a, const ScreenPoint& b, double width, const std::array<int, 3>& rgb,
                     PixelRows rows) {
  composite(rgb_, size_, {band(a, b, width / 2)}, rgb, 1, rows);
}

std::string PngCanvas::png() const {
  // Each row behind filter type 1 (each byte less the one a pixel before): the picture's flat areas become zeros.
  // Compressed at zlib's fastest level: half the time of the default for a file 15 % larger (rockerarm: 215 KB), and
  // the picture is the last thing gsm run waits for.
  const std::size_t row = static_cast<std::size_t>(size_) * 3;
  std::string raw;
  raw.reserve((row + 1) * size_);
  std::vector<unsigned char> bytes(row);
  for (int y = 0; y < size_; ++y) {
    for (std::size_t i = 0; i < row; ++i)
      bytes[i] = static_cast<unsigned char>(std::clamp<double>(rgb_[y * row + i], 0, 255) + 0.5);  // lround (exact: a float + 0.5 in double)
    raw.push_back(1);
    for (std::size_t i = 0; i < row; ++i) raw.push_back(static_cast<char>(bytes[i] - (i >= 3 ? bytes[i - 3] : 0)));
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), Z_BEST_SPEED) != Z_OK)
    throw std::runtime_error("gsm.png: zlib could not compress the picture");
  packed.resize(packed_size);
  std::string header;
  put_u32(header, static_cast<std::uint32_t>(size_));
  put_u32(header, static_cast<std::uint32_t>(size_));
  header += std::string{8, 2, 0, 0, 0};  // 8 bits per channel, RGB, deflate, filtered by rows, not interlaced
  std::string out = "\x89PNG\r\n\x1a\n";
  put_chunk(out, "IHDR", header);
  put_chunk(out, "IDAT", packed);
  put_chunk(out, "IEND", "");
  return out;
}

}  // namespace gsm::sweep
