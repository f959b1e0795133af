#pragma once
// The sweep's output files (docs/gsm.md): gsm.json (schema gsm.gsm/1), gsm.ply, gsm.obj and gsm.ma, each
// written beside its target and renamed, so a failed run leaves no half-written file.
#include <cstddef>
#include <string>

#include "robust/sweep/sweep.hpp"

namespace gsm::sweep {

std::string gsm_json(const GsmResult& gsm);
std::string gsm_ply(const GsmResult& gsm);
std::string gsm_obj(const GsmResult& gsm);
std::string gsm_ma(const GsmResult& gsm);

// A picture of the GSM coloured by sheet inside the faint surface (the paper's Figure 7): an orthographic view
// looking mostly along the bounding box's thinnest axis, triangles drawn back to front, Lambert-shaded; with more
// than max_picture_faces faces, runs of neighbouring faces of one sheet are drawn as one shape.
constexpr std::size_t max_picture_faces = 40000;
std::string gsm_svg(const GsmResult& gsm);

// Writes gsm.json, gsm.ply, gsm.obj and gsm.ma into `directory` (which must exist); gsm.svg (gsm_svg) is the
// caller's, which draws the picture alongside.
void write_gsm(const std::string& directory, const GsmResult& gsm);

// The RGB colour a sheet is drawn with (golden-ratio hues, so neighbouring ids differ).
std::array<int, 3> sheet_colour(int sheet);

}  // namespace gsm::sweep
