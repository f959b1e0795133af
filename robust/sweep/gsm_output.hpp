#pragma once
// The sweep's output files (docs/gsm.md): gsm.json (schema gsm.gsm/1), gsm.ply, gsm.obj and gsm.ma, each
// written beside its target and renamed, so a failed run leaves no half-written file.
#include <cstddef>
#include <string>

#include "robust/sweep/png_canvas.hpp"
#include "robust/sweep/sweep.hpp"

namespace gsm::sweep {

std::string gsm_json(const GsmResult& gsm);
std::string gsm_ply(const GsmResult& gsm);
std::string gsm_obj(const GsmResult& gsm);
std::string gsm_ma(const GsmResult& gsm);

// A picture of the GSM coloured by sheet inside the faint surface (the paper's Figure 7): an orthographic view
// looking mostly along the bounding box's thinnest axis, triangles drawn back to front, Lambert-shaded; with more
// than max_picture_faces faces, runs of neighbouring faces of one sheet are drawn as one shape. gsm_picture projects
// it once; picture_svg (gsm.svg) and picture_png (gsm.png) draw the same shapes.
constexpr std::size_t max_picture_faces = 40000;
constexpr int picture_size = 900;  // pixels, square
struct PictureShape {
  double depth;  // drawn in increasing order
  enum Kind { surface, sheet, curve } kind;
  std::vector<ScreenPoint> points;  // surface and sheet: triangles, three points each; curve: a segment's two ends
  std::array<int, 3> rgb;           // a sheet's shaded colour
};
std::vector<PictureShape> gsm_picture(const GsmResult& gsm);
std::string picture_svg(const std::vector<PictureShape>& shapes);
std::string picture_png(const std::vector<PictureShape>& shapes);

// Writes gsm.json, gsm.ply, gsm.obj and gsm.ma into `directory` (which must exist); gsm.svg and gsm.png are the
// caller's, which draws the picture alongside.
void write_gsm(const std::string& directory, const GsmResult& gsm);

// The RGB colour a sheet is drawn with (golden-ratio hues, so neighbouring ids differ).
std::array<int, 3> sheet_colour(int sheet);

}  // namespace gsm::sweep
