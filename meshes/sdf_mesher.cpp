#include "meshes/sdf_mesher.hpp"

#include <cmath>
#include <vector>

namespace swivel {
namespace {

Vec3f gradient(const Sdf& f, const Vec3f& p, float e) {
  const Vec3f g(f(p + Vec3f(e, 0, 0)) - f(p - Vec3f(e, 0, 0)), f(p + Vec3f(0, e, 0)) - f(p - Vec3f(0, e, 0)),
                f(p + Vec3f(0, 0, e)) - f(p - Vec3f(0, 0, e)));
  const float n = g.norm();
  return n > 0 ? Vec3f(g / n) : Vec3f::UnitZ();
}

}  // namespace

TriangleMesh mesh_sdf(const Sdf& sdf, const Bounds& box, float h) {
  TriangleMesh m;
  const Vec3f lo = box.lo - Vec3f::Constant(2 * h);
  const Vec3f span = box.hi - box.lo + Vec3f::Constant(4 * h);
  const int nx = static_cast<int>(std::ceil(span.x() / h)) + 1, ny = static_cast<int>(std::ceil(span.y() / h)) + 1,
            nz = static_cast<int>(std::ceil(span.z() / h)) + 1;
  auto gid = [&](int i, int j, int k) { return (size_t(k) * ny + j) * nx + i; };
  auto point = [&](int i, int j, int k) { return Vec3f(lo.x() + i * h, lo.y() + j * h, lo.z() + k * h); };
  std::vector<float> d(size_t(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) d[gid(i, j, k)] = sdf(point(i, j, k));

  // One vertex per cell with a sign change: the mean of its edge crossings,
  // then Newton steps onto the surface.
  std::vector<int> cell_vertex(size_t(nx) * ny * nz, -1);
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int edge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  const float e = 0.25f * h;
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        float v[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = d[gid(i + corner[c][0], j + corner[c][1], k + corner[c][2])];
          inside += v[c] < 0;
        }
        if (inside == 0 || inside == 8) continue;
        Vec3f sum = Vec3f::Zero();
        int n = 0;
        for (const auto& ed : edge) {
          const float a = v[ed[0]], b = v[ed[1]];
          if ((a < 0) == (b < 0)) continue;
          const float t = a / (a - b);
          const Vec3f pa = point(i + corner[ed[0]][0], j + corner[ed[0]][1], k + corner[ed[0]][2]);
          const Vec3f pb = point(i + corner[ed[1]][0], j + corner[ed[1]][1], k + corner[ed[1]][2]);
          sum += pa + t * (pb - pa);
          ++n;
        }
        Vec3f p = sum / float(n);
        const Vec3f cell_lo = point(i, j, k), cell_hi = point(i + 1, j + 1, k + 1);
        for (int it = 0; it < 3; ++it) {
          const float dist = sdf(p);
          if (std::abs(dist) < 1e-6f) break;
          p -= dist * gradient(sdf, p, e);
        }
        // Stay in the cell's neighbourhood (sharp features can pull a vertex away).
        p = p.cwiseMax(cell_lo - Vec3f::Constant(0.5f * h)).cwiseMin(cell_hi + Vec3f::Constant(0.5f * h));
        cell_vertex[gid(i, j, k)] = static_cast<int>(m.positions.size());
        m.positions.push_back(p);
        m.normals.push_back(gradient(sdf, p, e));
      }

  // One quad per crossed grid edge, between the four cells around it.
  for (int k = 1; k + 1 < nz; ++k)
    for (int j = 1; j + 1 < ny; ++j)
      for (int i = 1; i + 1 < nx; ++i) {
        const float d0 = d[gid(i, j, k)];
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          int g1[3] = {i, j, k};
          g1[a] += 1;
          const float d1 = d[gid(g1[0], g1[1], g1[2])];
          if ((d0 < 0) == (d1 < 0)) continue;
          int q[4];
          static const int off[4][2] = {{0, 0}, {-1, 0}, {-1, -1}, {0, -1}};
          bool ok = true;
          for (int s = 0; s < 4 && ok; ++s) {
            int cell[3] = {i, j, k};
            cell[b] += off[s][0];
            cell[c] += off[s][1];
            q[s] = cell_vertex[gid(cell[0], cell[1], cell[2])];
            ok = q[s] >= 0;
          }
          if (!ok) continue;
          if (!(d0 < 0)) std::swap(q[1], q[3]);  // outward normal along −a
          const uint32_t u[4] = {uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2]), uint32_t(q[3])};
          // Split along the shorter diagonal.
          if ((m.positions[u[0]] - m.positions[u[2]]).squaredNorm() <= (m.positions[u[1]] - m.positions[u[3]]).squaredNorm()) {
            m.triangles.push_back({u[0], u[1], u[2]});
            m.triangles.push_back({u[0], u[2], u[3]});
          } else {
            m.triangles.push_back({u[0], u[1], u[3]});
            m.triangles.push_back({u[1], u[2], u[3]});
          }
        }
      }
  return m;
}

}  // namespace swivel
