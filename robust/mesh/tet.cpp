#include "robust/mesh/tet.hpp"

#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <system_error>
#include <thread>
#include <unordered_map>

#include "reference/core/input_error.hpp"

namespace gsm::mesh {

struct PrefaultedHeap::Helper {
  static constexpr std::size_t block = std::size_t(1) << 20;
  std::vector<char*> blocks;
  std::atomic<bool> stop{false};
  std::thread toucher;
};

PrefaultedHeap::PrefaultedHeap(const SurfaceMesh& surface) : helper_(std::make_unique<Helper>()) {
  const std::size_t bytes = std::min<std::size_t>(2560 * surface.triangles.size(), std::size_t(1) << 30);
  // Reserved first, so the blocks are contiguous and merge as they are freed: one free run, not holes between lists.
  helper_->blocks.reserve(bytes / Helper::block);
  for (std::size_t k = 0; k < bytes / Helper::block; ++k)
    if (char* b = static_cast<char*>(std::malloc(Helper::block))) helper_->blocks.push_back(b);
  auto touch_and_free = [h = helper_.get()] {
    for (char* b : h->blocks) {
      // volatile: stores into memory freed right after are otherwise dead and may be dropped.
      if (!h->stop)
        for (std::size_t i = 0; i < Helper::block; i += 4096) static_cast<volatile char*>(b)[i] = 0;
      std::free(b);
    }
  };
  try {
    helper_->toucher = std::thread(touch_and_free);
  } catch (const std::system_error&) {  // no thread to be had: only freed, untouched
    helper_->stop = true;
    touch_and_free();
  }
}

PrefaultedHeap::~PrefaultedHeap() {
  helper_->stop = true;
  if (helper_->toucher.joinable()) helper_->toucher.join();
}

TetMesh tetrahedralize(const SurfaceMesh& surface, const std::string& switches) {
  for (char c : switches)
    if (!std::strchr("pqaYAOST0123456789./", c))
      throw InputError("--tetgen: switch '" + std::string(1, c) + "' is not allowed (allowed: p q a Y A O S T, numbers)");
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.points.size());
  in.pointlist = new REAL[3 * surface.points.size()];
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = surface.points[i][k];
  in.numberoffacets = static_cast<int>(surface.triangles.size());
  in.facetlist = new tetgenio::facet[surface.triangles.size()];
  for (std::size_t f = 0; f < surface.triangles.size(); ++f) {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) facet.polygonlist[0].vertexlist[k] = surface.triangles[f][k];
  }
  std::string sw = switches + "Qz";
  try {
    ::tetrahedralize(sw.data(), &in, &out);
  } catch (int code) {
    throw InputError("tetgen (switches " + switches + "): failed with error code " + std::to_string(code));
  }
  if (out.numberoftetrahedra <= 0) throw InputError("tetgen (switches " + switches + "): produced no tetrahedra");
  TetMesh mesh;
  mesh.points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
    for (int k = 0; k < 3; ++k) mesh.points[i][k] = out.pointlist[3 * i + k];
  mesh.tets.resize(out.numberoftetrahedra);
  const int corners = out.numberofcorners;  // 10 with second-order switch; only the first 4 are vertices
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k) mesh.tets[t][k] = out.tetrahedronlist[corners * t + k];
  // Constraint vertex ids refer to the input surface, so its vertices must keep their numbers.
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    if (i >= mesh.points.size() || mesh.points[i] != surface.points[i])
      throw InputError("tetgen (switches " + switches + "): did not keep input vertex " + std::to_string(i) + " in place");
  finish_tet_mesh(mesh, "tetgen output");
  return mesh;
}

TetMesh read_medit(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot open");
  TetMesh mesh;
  std::string word;
  bool saw_header = false;
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  // Every number takes at least two bytes (a digit and a separator): a count the rest of the file cannot hold is
  // refused before anything is allocated for it.
  auto read_count = [&](const char* block, int numbers_per_entry) {
    long n = -1;
    if (!(file >> n) || n < 0) throw InputError(path + ": bad count in block " + block);
    const long double need = 2.0L * numbers_per_entry * n;
    if (need > file_size)
      throw InputError(path + ": block " + block + " claims " + std::to_string(n) + " entries, which need at least " +
                       std::to_string(static_cast<unsigned long long>(need)) + " bytes; the file has " +
                       std::to_string(file_size));
    return n;
  };
  while (file >> word) {
    if (word[0] == '#') { std::getline(file, word); continue; }
    if (word == "MeshVersionFormatted") { saw_header = true; file >> word; continue; }
    if (word == "Dimension") {
      int d = 0;
      if (!(file >> d) || d != 3) throw InputError(path + ": Dimension must be 3");
      continue;
    }
    if (word == "End") break;
    if (word == "Vertices") {
      const long n = read_count("Vertices", 4);
      mesh.points.resize(n);
      for (long i = 0; i < n; ++i) {
        std::string x[3];
        long ref;
        if (!(file >> x[0] >> x[1] >> x[2] >> ref)) throw InputError(path + ": truncated Vertices block at vertex " + std::to_string(i + 1));
        for (int k = 0; k < 3; ++k) {
          char* end = nullptr;
          mesh.points[i][k] = std::strtod(x[k].c_str(), &end);
          if (*end != '\0' || !std::isfinite(mesh.points[i][k]))
            throw InputError(path + ": vertex " + std::to_string(i + 1) + " has a bad coordinate '" + x[k] + "'");
        }
      }
      continue;
    }
    // Blocks other than Tetrahedra have a known number of integers per entry and are skipped.
    static const std::unordered_map<std::string, int> ints_per_entry{
        {"Edges", 3}, {"Triangles", 4}, {"Quadrilaterals", 5}, {"Tetrahedra", 5}, {"Corners", 1},
        {"Ridges", 1}, {"RequiredVertices", 1}, {"RequiredEdges", 1}, {"RequiredTriangles", 1}, {"Hexahedra", 9}};
    const auto it = ints_per_entry.find(word);
    if (it == ints_per_entry.end()) throw InputError(path + ": unknown Medit keyword '" + word + "'");
    const long n = read_count(word.c_str(), it->second);
    if (word == "Tetrahedra") {
      mesh.tets.resize(n);
      for (long t = 0; t < n; ++t) {
        long v[4], ref;
        if (!(file >> v[0] >> v[1] >> v[2] >> v[3] >> ref)) throw InputError(path + ": truncated Tetrahedra block at tet " + std::to_string(t + 1));
        for (int k = 0; k < 4; ++k) {
          if (v[k] < 1 || v[k] > static_cast<long>(mesh.points.size()))
            throw InputError(path + ": tet " + std::to_string(t + 1) + " refers to vertex " + std::to_string(v[k]) + ", out of range");
          mesh.tets[t][k] = static_cast<int>(v[k] - 1);
        }
      }
    } else {
      long x;
      for (long i = 0; i < n * it->second; ++i)
        if (!(file >> x)) throw InputError(path + ": truncated " + word + " block");
    }
  }
  if (!saw_header) throw InputError(path + ": not a Medit file (no MeshVersionFormatted)");
  if (mesh.tets.empty()) throw InputError(path + ": no Tetrahedra");
  finish_tet_mesh(mesh, path);
  return mesh;
}

void finish_tet_mesh(TetMesh& mesh, const std::string& origin) {
  const auto& X = mesh.points;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    auto& v = mesh.tets[t];
    double e[3][3];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) e[r][k] = X[v[r + 1]][k] - X[v[0]][k];
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    if (det == 0 || !std::isfinite(det)) throw InputError(origin + ": tet " + std::to_string(t) + " is flat (zero volume)");
    if (det < 0) std::swap(v[2], v[3]);
  }
  // An isolated vertex would make the harmonic system singular.
  std::vector<char> used(X.size(), 0);
  for (const auto& v : mesh.tets)
    for (int i : v) used[i] = 1;
  for (std::size_t i = 0; i < X.size(); ++i)
    if (!used[i]) throw InputError(origin + ": vertex " + std::to_string(i) + " belongs to no tet");
  // A face of a positive tet (v0..v3) opposite v_k, listed so its normal points away from v_k.
  static constexpr int face_of[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  const auto boundary = unshared_faces(mesh);
  if (!boundary) throw InputError(origin + ": a triangle is shared by more than two tets");
  mesh.boundary_faces.clear();
  for (const TetFace& face : *boundary) {
    const auto& v = mesh.tets[face.tet];
    const int* f = face_of[face.corner];
    mesh.boundary_faces.push_back({v[f[0]], v[f[1]], v[f[2]]});
  }
  std::sort(mesh.boundary_faces.begin(), mesh.boundary_faces.end());
}

SurfaceMesh boundary_surface(const TetMesh& mesh) { return {mesh.points, mesh.boundary_faces}; }

std::vector<TetFace> faces_by_corners(const TetMesh& mesh) {
  std::vector<TetFace> unsorted;
  unsorted.reserve(4 * mesh.tets.size());
  std::vector<std::size_t> bucket_end(mesh.points.size() + 1, 0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> key;
      for (int j = 0, m = 0; j < 4; ++j)
        if (j != k) key[m++] = mesh.tets[t][j];
      std::sort(key.begin(), key.end());
      unsorted.push_back({key, static_cast<int>(t), k});
      ++bucket_end[key[0] + 1];
    }
  std::partial_sum(bucket_end.begin(), bucket_end.end(), bucket_end.begin());
  std::vector<TetFace> faces(unsorted.size());
  for (const TetFace& f : unsorted) faces[bucket_end[f.key[0]]++] = f;  // each bucket's start moves to its end
  std::size_t begin = 0;
  for (std::size_t v = 0; v < mesh.points.size(); begin = bucket_end[v++])
    std::sort(faces.begin() + static_cast<std::ptrdiff_t>(begin), faces.begin() + static_cast<std::ptrdiff_t>(bucket_end[v]),
              [](const TetFace& x, const TetFace& y) { return x.key < y.key; });
  return faces;
}

std::optional<std::vector<TetFace>> unshared_faces(const TetMesh& mesh) {
  const std::vector<TetFace> faces = faces_by_corners(mesh);
  std::vector<TetFace> out;
  for (std::size_t i = 0, j; i < faces.size(); i = j) {
    for (j = i + 1; j < faces.size() && faces[j].key == faces[i].key;) ++j;
    if (j - i > 2) return std::nullopt;
    if (j - i == 1) out.push_back(faces[i]);
  }
  return out;
}

std::vector<std::array<int, 4>> face_neighbours(const TetMesh& mesh) {
  std::vector<std::array<int, 4>> neighbour(mesh.tets.size(), {-1, -1, -1, -1});
  const std::vector<TetFace> faces = faces_by_corners(mesh);
  for (std::size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].key == faces[i + 1].key) {
      neighbour[faces[i].tet][faces[i].corner] = faces[i + 1].tet;
      neighbour[faces[i + 1].tet][faces[i + 1].corner] = faces[i].tet;
      ++i;
    }
  return neighbour;
}

}  // namespace gsm::mesh
