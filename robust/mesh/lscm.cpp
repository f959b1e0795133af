// CGAL translation unit: LSCM parameterization.
#include "robust/mesh/lscm.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <cmath>

namespace gsm::mesh {
namespace {
using K = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<K::Point_3>;
namespace SMP = CGAL::Surface_mesh_parameterization;
}  // namespace

Flattening flatten_lscm(const SliceMesh& mesh) {
  Flattening result;
  SM sm;
  for (const auto& p : mesh.points) sm.add_vertex(K::Point_3(p[0], p[1], p[2]));
  for (const auto& t : mesh.triangles)
    if (sm.add_face(SM::Vertex_index(t[0]), SM::Vertex_index(t[1]), SM::Vertex_index(t[2])) == SM::null_face()) {
      result.failure = "not a manifold triangle mesh";
      return result;
    }
  const auto border = CGAL::Polygon_mesh_processing::longest_border(sm).first;
  if (border == SM::null_halfedge()) {
    result.failure = "no boundary";
    return result;
  }
  auto uvmap = sm.add_property_map<SM::Vertex_index, K::Point_2>("v:uv").first;
  const auto status = SMP::parameterize(sm, SMP::LSCM_parameterizer_3<SM>(), border, uvmap);
  if (status != SMP::OK) {
    result.failure = SMP::get_error_message(status);
    return result;
  }
  result.uv.resize(mesh.points.size());
  for (auto v : sm.vertices()) result.uv[std::size_t(v)] = {uvmap[v].x(), uvmap[v].y()};

  auto signed_area = [&](const std::array<int, 3>& t) {
    const auto &a = result.uv[t[0]], &b = result.uv[t[1]], &c = result.uv[t[2]];
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  };
  double area2 = 0, area3 = 0;
  for (const auto& t : mesh.triangles) area2 += signed_area(t);
  for (auto f : sm.faces()) area3 += CGAL::Polygon_mesh_processing::face_area(f, sm);
  if (!(std::abs(area2) > 0) || !std::isfinite(area2)) {
    result.failure = "degenerate parameterization (zero total area)";
    return result;
  }
  // LSCM fixes scale and orientation only through its two pinned vertices: mirror to counter-clockwise and
  // scale to the 3D area so the curve lives in mesh units.
  const double s = std::sqrt(area3 / std::abs(area2));
  for (auto& q : result.uv) q = {area2 < 0 ? -q[0] * s : q[0] * s, q[1] * s};
  for (const auto& t : mesh.triangles) result.flipped += signed_area(t) <= 0;
  return result;
}

}  // namespace gsm::mesh
