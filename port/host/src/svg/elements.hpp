// The pieces every panel of the picture is drawn with: numbers as the file
// writes them, escaped text, axis ticks, and the few SVG elements the panels
// share (text, lines, rectangles, panel frames, the start and goal marks).
#pragma once

#include <string>
#include <vector>

namespace mpso_host::svg {

// Fixed decimals, trailing zeros dropped ("1.50" -> "1.5", "-0" -> "0").
std::string num(double v, int decimals = 1);
std::string esc(const std::string& raw);

double nice_step(double span, int target);
int step_decimals(double step);
std::vector<double> ticks(double from, double to, double step);

struct Rect {
  double x, y, w, h;
};

std::string text(double x, double y, const std::string& t, const std::string& cls, const char* anchor = "start");
std::string line(double x0, double y0, double x1, double y1, const std::string& cls);
std::string rect(const Rect& r, const std::string& attrs);
std::string panel(const Rect& r, const std::string& caption);
std::string rotated_label(double x, double y, const std::string& t);
std::string clip_rect(const char* id, const Rect& r);
std::string endpoint_marks(double sx, double sy, double gx, double gy, double r);

}  // namespace mpso_host::svg
