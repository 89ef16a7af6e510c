#include "faces.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mpso_host::svg {

// Exposed faces of the window's cells (at most three per cell face the camera).
std::size_t count_faces(const Voxels& v, const Camera& cam, std::size_t stop_above) {
  std::size_t faces = 0;
  const Window& w = v.win;
  for (int z = w.lo[2]; z <= w.hi[2] && faces <= stop_above; ++z)
    for (int y = w.lo[1]; y <= w.hi[1]; ++y)
      for (int x = w.lo[0]; x <= w.hi[0]; ++x) {
        if (!v.at(x, y, z)) continue;
        faces += v.at(x + cam.sign[0], y, z) ? 0U : 1U;
        faces += v.at(x, y + cam.sign[1], z) ? 0U : 1U;
        faces += v.at(x, y, z + cam.sign[2]) ? 0U : 1U;
      }
  return faces;
}

std::vector<Face> exposed_faces(const Voxels& v, const Camera& cam) {
  std::vector<Face> out;
  const Window& w = v.win;
  for (int z = w.lo[2]; z <= w.hi[2]; ++z)
    for (int y = w.lo[1]; y <= w.hi[1]; ++y)
      for (int x = w.lo[0]; x <= w.hi[0]; ++x) {
        if (!v.at(x, y, z)) continue;
        const int c[3] = {x, y, z};
        const long key = static_cast<long>(cam.sign[0]) * x + static_cast<long>(cam.sign[1]) * y +
                         static_cast<long>(cam.sign[2]) * z;
        for (int a = 0; a < 3; ++a) {
          int n[3] = {x, y, z};
          n[a] += cam.sign[a];
          if (v.at(n[0], n[1], n[2])) continue;  // hidden behind its neighbour
          const int b = (a + 1) % 3, d = (a + 2) % 3;
          // Corners of the face, going round: (b,d) = (-,-), (+,-), (+,+), (-,+).
          Face f{key, a, {}, {}, 0U};
          const double sb[4] = {-0.5, 0.5, 0.5, -0.5}, sd[4] = {-0.5, -0.5, 0.5, 0.5};
          for (int k = 0; k < 4; ++k) {
            P3 p = {static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)};
            p[static_cast<std::size_t>(a)] += 0.5 * cam.sign[a];
            p[static_cast<std::size_t>(b)] += sb[k];
            p[static_cast<std::size_t>(d)] += sd[k];
            f.x[k] = std::lround(cam.sx(p) * 10.0);
            f.y[k] = std::lround(cam.sy(p) * 10.0);
          }
          // Edge k joins corners k and k+1; its coplanar neighbour lies across it.
          const int across_axis[4] = {d, b, d, b};
          const int across_dir[4] = {-1, 1, 1, -1};
          for (int k = 0; k < 4; ++k) {
            int m[3] = {c[0], c[1], c[2]};
            m[across_axis[k]] += across_dir[k];
            int mf[3] = {m[0], m[1], m[2]};
            mf[a] += cam.sign[a];
            const bool continues = v.at(m[0], m[1], m[2]) && !v.at(mf[0], mf[1], mf[2]);
            if (!continues) f.outline |= 1U << k;
          }
          out.push_back(f);
        }
      }
  return out;
}

// Drops what later faces cover completely: the faces are painted in order
// into a buffer of half-pixel samples, a face that keeps no sample is left
// out, and so is an edge whose face owns no sample just inside it. Dense maps
// hide much of their surface behind itself, and the file shrinks by that much
// while the picture stays the same (to the half pixel).
void cull_hidden(std::vector<Face>& faces) {
  if (faces.empty()) return;
  constexpr long kSample = 5;  // tenths of a pixel per sample
  long x0 = faces[0].x[0], x1 = x0, y0 = faces[0].y[0], y1 = y0;
  for (const Face& f : faces)
    for (int k = 0; k < 4; ++k) {
      x0 = std::min(x0, f.x[k]);
      x1 = std::max(x1, f.x[k]);
      y0 = std::min(y0, f.y[k]);
      y1 = std::max(y1, f.y[k]);
    }
  const long nx = (x1 - x0) / kSample + 2, ny = (y1 - y0) / kSample + 2;
  std::vector<std::int32_t> owner(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), -1);
  const auto cell = [&](double px, double py) -> std::int32_t* {
    const auto i = static_cast<long>(std::floor((px - static_cast<double>(x0)) / kSample));
    const auto j = static_cast<long>(std::floor((py - static_cast<double>(y0)) / kSample));
    if (i < 0 || j < 0 || i >= nx || j >= ny) return nullptr;
    return &owner[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
  };
  // A point is inside a convex quad when it is on the same side of all four edges.
  const auto inside = [](const Face& f, double px, double py) {
    int pos = 0, neg = 0;
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      const double cr = static_cast<double>(f.x[k1] - f.x[k]) * (py - static_cast<double>(f.y[k])) -
                        static_cast<double>(f.y[k1] - f.y[k]) * (px - static_cast<double>(f.x[k]));
      pos += cr > 0.0 ? 1 : 0;
      neg += cr < 0.0 ? 1 : 0;
    }
    return pos == 0 || neg == 0;
  };
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Face& f = faces[fi];
    const long fx0 = std::min(std::min(f.x[0], f.x[1]), std::min(f.x[2], f.x[3]));
    const long fx1 = std::max(std::max(f.x[0], f.x[1]), std::max(f.x[2], f.x[3]));
    const long fy0 = std::min(std::min(f.y[0], f.y[1]), std::min(f.y[2], f.y[3]));
    const long fy1 = std::max(std::max(f.y[0], f.y[1]), std::max(f.y[2], f.y[3]));
    for (long j = (fy0 - y0) / kSample; j <= (fy1 - y0) / kSample && j < ny; ++j)
      for (long i = (fx0 - x0) / kSample; i <= (fx1 - x0) / kSample && i < nx; ++i) {
        const double px = static_cast<double>(x0 + i * kSample) + kSample / 2.0;
        const double py = static_cast<double>(y0 + j * kSample) + kSample / 2.0;
        if (inside(f, px, py)) {
          owner[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)] =
              static_cast<std::int32_t>(fi);
        }
      }
  }
  std::vector<bool> seen(faces.size(), false);
  for (const std::int32_t o : owner) {
    if (o >= 0) seen[static_cast<std::size_t>(o)] = true;
  }
  std::vector<Face> kept;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    if (!seen[fi]) continue;
    Face f = faces[fi];
    double cx = 0.0, cy = 0.0;
    for (int k = 0; k < 4; ++k) {
      cx += static_cast<double>(f.x[k]) / 4.0;
      cy += static_cast<double>(f.y[k]) / 4.0;
    }
    for (int k = 0; k < 4; ++k) {
      if ((f.outline & (1U << k)) == 0U) continue;
      const int k1 = (k + 1) % 4;
      const double ex = static_cast<double>(f.x[k1] - f.x[k]), ey = static_cast<double>(f.y[k1] - f.y[k]);
      const int steps = std::max(2, static_cast<int>(std::hypot(ex, ey) / kSample) + 1);
      bool edge_shown = false;
      for (int t = 0; t <= steps && !edge_shown; ++t) {
        const double px = static_cast<double>(f.x[k]) + ex * t / steps;
        const double py = static_cast<double>(f.y[k]) + ey * t / steps;
        const double dx = cx - px, dy = cy - py, dl = std::hypot(dx, dy);
        if (dl < 1e-9) continue;
        const double in = std::min(0.45, 6.0 / dl);  // 0.6 px towards the face's centre
        const std::int32_t* o = cell(px + dx * in, py + dy * in);
        edge_shown = o != nullptr && *o == static_cast<std::int32_t>(fi);
      }
      if (!edge_shown) f.outline &= ~(1U << k);
    }
    kept.push_back(f);
  }
  faces.swap(kept);
}

}  // namespace mpso_host::svg
