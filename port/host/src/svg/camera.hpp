// The 3D view's orthographic camera: a direction given by azimuth and
// elevation, the screen axes, and the scale and offset that fit a window's
// volume into a rectangle of the picture.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "elements.hpp"
#include "window.hpp"

namespace mpso_host::svg {

using P3 = std::array<double, 3>;

constexpr double kPi = 3.14159265358979323846;

struct Camera {
  P3 dir{};    // towards the viewer
  P3 right{};  // screen x
  P3 up{};     // screen -y
  int sign[3] = {1, 1, 1};
  double scale = 1.0, ox = 0.0, oy = 0.0;

  Camera(double azimuth_deg, double elevation_deg) {
    const double az = azimuth_deg * kPi / 180.0, el = elevation_deg * kPi / 180.0;
    dir = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    const double rn = std::hypot(dir[0], dir[1]);
    right = {-dir[1] / rn, dir[0] / rn, 0.0};
    up = {dir[1] * right[2] - dir[2] * right[1], dir[2] * right[0] - dir[0] * right[2],
          dir[0] * right[1] - dir[1] * right[0]};
    for (int a = 0; a < 3; ++a) sign[a] = dir[static_cast<std::size_t>(a)] > 0.0 ? 1 : -1;
  }
  double raw_x(const P3& p) const { return p[0] * right[0] + p[1] * right[1] + p[2] * right[2]; }
  double raw_y(const P3& p) const { return -(p[0] * up[0] + p[1] * up[1] + p[2] * up[2]); }
  double sx(const P3& p) const { return ox + scale * raw_x(p); }
  double sy(const P3& p) const { return oy + scale * raw_y(p); }
  std::string pt(const P3& p) const { return num(sx(p)) + " " + num(sy(p)); }

  // Scale and offset so that the whole window volume fits the rectangle.
  void fit(const Window& w, const Rect& r) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int k = 0; k < 8; ++k) {
      const P3 c = {(k & 1) ? w.hi[0] + 0.5 : w.lo[0] - 0.5, (k & 2) ? w.hi[1] + 0.5 : w.lo[1] - 0.5,
                    (k & 4) ? w.hi[2] + 0.5 : w.lo[2] - 0.5};
      x0 = std::min(x0, raw_x(c));
      x1 = std::max(x1, raw_x(c));
      y0 = std::min(y0, raw_y(c));
      y1 = std::max(y1, raw_y(c));
    }
    scale = std::min(r.w / (x1 - x0), r.h / (y1 - y0));
    ox = r.x + (r.w - scale * (x1 - x0)) / 2.0 - scale * x0;
    oy = r.y + (r.h - scale * (y1 - y0)) / 2.0 - scale * y0;
  }
};

// The 3D view's camera. render_svg counts the faces it would show before it
// picks the 3D view, so both must look from the same direction.
inline Camera view_3d_camera() { return Camera(-58.0, 26.0); }

}  // namespace mpso_host::svg
