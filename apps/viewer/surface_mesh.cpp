#include "surface_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace hamilton::viewer {

namespace {

std::array<int, 3> grid_counts(const Vector3& extent, int cells) {
  const double h = extent.maxCoeff() / cells;
  std::array<int, 3> n{};
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, int(std::ceil(extent[k] / h)));
  return n;
}

TriangleMesh height_field(const GraphSurface& s, const Vector3& lo, const Vector3& hi, int cells) {
  const std::array<int, 3> n = grid_counts(hi - lo, cells);
  const int nx = n[0], ny = n[1];
  TriangleMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = lo.x() + (hi.x() - lo.x()) * i / nx, y = lo.y() + (hi.y() - lo.y()) * j / ny;
      m.positions.insert(m.positions.end(), {x, y, s.graph(x, y).f});
    }
  auto at = [nx](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                         at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

// Vertices on grid edges, shared by the triangles that cut the same edge:
// keyed by the edge's two grid points.
class EdgeVertices {
 public:
  explicit EdgeVertices(TriangleMesh& m) : m_(m) {}
  void add(std::size_t a, std::size_t b, const Vector3& pa, const Vector3& pb, double fa,
           double fb) {
    const auto key = std::minmax(a, b);
    auto [it, fresh] = index_.try_emplace(key, static_cast<std::uint32_t>(m_.positions.size() / 3));
    if (fresh) {
      const double t = fa / (fa - fb);
      const Vector3 p = pa + t * (pb - pa);
      m_.positions.insert(m_.positions.end(), {p.x(), p.y(), p.z()});
    }
    m_.indices.push_back(it->second);
  }

 private:
  TriangleMesh& m_;
  std::map<std::pair<std::size_t, std::size_t>, std::uint32_t> index_;
};

// One tetrahedron's piece of the surface: a triangle where one corner has
// the other sign, two where two have. `g` are the corners' grid indices.
void march_tetrahedron(const std::array<std::size_t, 4>& g, const std::array<Vector3, 4>& p,
                       const std::array<double, 4>& f, EdgeVertices& out) {
  std::array<int, 4> inside{}, outside{};
  int ni = 0, no = 0;
  for (int k = 0; k < 4; ++k) (f[k] < 0.0 ? inside[ni++] : outside[no++]) = k;
  if (ni == 0 || no == 0) return;
  auto cut = [&](int a, int b) { out.add(g[a], g[b], p[a], p[b], f[a], f[b]); };
  if (ni == 1 || no == 1) {
    const int lone = ni == 1 ? inside[0] : outside[0];
    const std::array<int, 4>& rest = ni == 1 ? outside : inside;
    for (int k = 0; k < 3; ++k) cut(lone, rest[k]);
    return;
  }
  const std::pair<int, int> quad[4] = {{inside[0], outside[0]},
                                       {inside[0], outside[1]},
                                       {inside[1], outside[1]},
                                       {inside[1], outside[0]}};
  for (const int k : {0, 1, 2, 0, 2, 3}) cut(quad[k].first, quad[k].second);
}

TriangleMesh march(const Surface& s, const Vector3& lo, const Vector3& hi, int cells) {
  const std::array<int, 3> n = grid_counts(hi - lo, cells);
  auto point = [&](int i, int j, int k) {
    return Vector3(lo.x() + (hi.x() - lo.x()) * i / n[0], lo.y() + (hi.y() - lo.y()) * j / n[1],
                   lo.z() + (hi.z() - lo.z()) * k / n[2]);
  };
  std::vector<double> f(std::size_t((n[0] + 1) * (n[1] + 1) * (n[2] + 1)));
  auto index = [&](int i, int j, int k) {
    return std::size_t((k * (n[1] + 1) + j) * (n[0] + 1) + i);
  };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const double v = s.value(point(i, j, k));
        f[index(i, j, k)] = v == 0.0 ? 1e-300 : v;  // no corner exactly on it: no degenerate cuts
      }
  // The cube's corners 0..7 (bit 0: +x, bit 1: +y, bit 2: +z) and its six
  // tetrahedra around the diagonal 0-7.
  static const int kTets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                                  {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  TriangleMesh m;
  EdgeVertices out(m);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        std::array<std::size_t, 8> g{};
        std::array<Vector3, 8> p;
        std::array<double, 8> v{};
        for (int c = 0; c < 8; ++c) {
          const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
          g[c] = index(i + di, j + dj, k + dk);
          p[c] = point(i + di, j + dj, k + dk);
          v[c] = f[g[c]];
        }
        for (const auto& t : kTets)
          march_tetrahedron({g[t[0]], g[t[1]], g[t[2]], g[t[3]]},
                            {p[t[0]], p[t[1]], p[t[2]], p[t[3]]},
                            {v[t[0]], v[t[1]], v[t[2]], v[t[3]]}, out);
      }
  return m;
}

}  // namespace

TriangleMesh mesh_surface(const Surface& surface, const Vector3& lo, const Vector3& hi, int cells) {
  if (const GraphSurface* graph = surface.as_graph()) return height_field(*graph, lo, hi, cells);
  return march(surface, lo, hi, cells);
}

}  // namespace hamilton::viewer
