#include "elements.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mpso_host/visible_text.hpp"

namespace mpso_host::svg {

std::string num(double v, int decimals) {
  char buf[48];
  if (std::snprintf(buf, sizeof buf, "%.*f", decimals, v) < 0) return "0";
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

// Every text of the picture: visible() first, since XML 1.0 forbids most
// control characters even as references (a scenario name may hold any).
std::string esc(const std::string& raw) {
  const std::string t = visible(raw);
  std::string o;
  for (const char c : t) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// Tick step of the form {1, 2, 5} * 10^k giving about `target` ticks over `span`.
double nice_step(double span, int target) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

// Decimals that show a tick step exactly (0.25 needs 2, 5 needs 0).
int step_decimals(double step) {
  int d = 0;
  while (d < 4 && std::fabs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

// Multiples of `step` in [from, to] (an integer counter: no drifting float loop).
std::vector<double> ticks(double from, double to, double step) {
  std::vector<double> out;
  const double first = std::ceil(from / step - 1e-9);
  for (long i = 0; i < 1000; ++i) {
    const double g = (first + static_cast<double>(i)) * step;
    if (g > to + 1e-9 * std::max(1.0, std::fabs(to))) break;
    out.push_back(g);
  }
  return out;
}

std::string text(double x, double y, const std::string& t, const std::string& cls, const char* anchor) {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" class=\"" + cls + "\" text-anchor=\"" + anchor + "\">" +
         esc(t) + "</text>\n";
}

std::string line(double x0, double y0, double x1, double y1, const std::string& cls) {
  return "<line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y1) +
         "\" class=\"" + cls + "\"/>\n";
}

std::string rect(const Rect& r, const std::string& attrs) {
  return "<rect x=\"" + num(r.x) + "\" y=\"" + num(r.y) + "\" width=\"" + num(r.w) + "\" height=\"" + num(r.h) +
         "\" " + attrs + "/>\n";
}

// Panel frame with a caption above it.
std::string panel(const Rect& r, const std::string& caption) {
  return rect(r, "class=\"panel\"") + text(r.x + 12.0, r.y + 24.0, caption, "cap");
}

std::string rotated_label(double x, double y, const std::string& t) {
  return "<text transform=\"translate(" + num(x) + " " + num(y) + ") rotate(-90)\" class=\"axs\" text-anchor=\"middle\">" +
         esc(t) + "</text>\n";
}

std::string clip_rect(const char* id, const Rect& r) {
  return "<defs><clipPath id=\"" + std::string(id) + "\">" + rect(r, "") + "</clipPath></defs>\n";
}

std::string endpoint_marks(double sx, double sy, double gx, double gy, double r) {
  std::string o;
  o += "<circle cx=\"" + num(sx) + "\" cy=\"" + num(sy) + "\" r=\"" + num(r) + "\" class=\"start\"/>\n";
  o += text(sx, sy + r * 0.45, "S", "mark", "middle");
  o += "<circle cx=\"" + num(gx) + "\" cy=\"" + num(gy) + "\" r=\"" + num(r) + "\" class=\"goal\"/>\n";
  o += text(gx, gy + r * 0.45, "D", "mark", "middle");
  return o;
}

}  // namespace mpso_host::svg
