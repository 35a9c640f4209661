#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace flockxr::plot {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

/// A tick step of 1, 2 or 5 times a power of ten giving about five ticks.
double tick_step(double span) {
  const double raw = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10.0 * p;
}

}  // namespace

std::string scale_color(double t) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(stops[i][0] + f * (stops[i + 1][0] - stops[i][0])),
                static_cast<int>(stops[i][1] + f * (stops[i + 1][1] - stops[i][1])),
                static_cast<int>(stops[i][2] + f * (stops[i + 1][2] - stops[i][2])));
  return buf;
}

Panel::Panel(double x, double y, double w, double h, std::string title, Eigen::Vector2d x_range,
             Eigen::Vector2d y_range, std::string x_label, std::string y_label)
    : x_(x), y_(y), w_(w), h_(h), title_(std::move(title)), x_label_(std::move(x_label)),
      y_label_(std::move(y_label)), xr_(x_range), yr_(y_range) {}

double Panel::scale_x() const { return w_ / (xr_[1] - xr_[0]); }
double Panel::scale_y() const { return h_ / (yr_[1] - yr_[0]); }

Eigen::Vector2d Panel::to_px(const Eigen::Vector2d& p) const {
  return {x_ + (p.x() - xr_[0]) * scale_x(), y_ + h_ - (p.y() - yr_[0]) * scale_y()};
}

void Panel::polyline(const std::vector<Eigen::Vector2d>& points, const std::string& color, double width) {
  if (points.size() < 2) return;
  std::string d;
  for (const auto& p : points) {
    const auto q = to_px(p);
    d += num(q.x()) + "," + num(q.y()) + " ";
  }
  body_ += "<polyline fill=\"none\" stroke=\"" + color + "\" stroke-width=\"" + num(width) + "\" points=\"" + d + "\"/>\n";
}

void Panel::colored_polyline(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double vmin,
                             double vmax, double width) {
  const double span = std::max(vmax - vmin, 1e-9);
  for (std::size_t i = 1; i < points.size() && i < values.size(); ++i) {
    const auto a = to_px(points[i - 1]), b = to_px(points[i]);
    body_ += "<line x1=\"" + num(a.x()) + "\" y1=\"" + num(a.y()) + "\" x2=\"" + num(b.x()) + "\" y2=\"" + num(b.y()) +
             "\" stroke=\"" + scale_color((values[i] - vmin) / span) + "\" stroke-width=\"" + num(width) +
             "\" stroke-linecap=\"round\"/>\n";
  }
}

void Panel::rect(const Eigen::Vector2d& min, const Eigen::Vector2d& max, const std::string& fill) {
  const auto a = to_px(Eigen::Vector2d(min.x(), max.y())), b = to_px(Eigen::Vector2d(max.x(), min.y()));
  body_ += "<rect x=\"" + num(a.x()) + "\" y=\"" + num(a.y()) + "\" width=\"" + num(b.x() - a.x()) + "\" height=\"" +
           num(b.y() - a.y()) + "\" fill=\"" + fill + "\"/>\n";
}

void Panel::circle(const Eigen::Vector2d& center, double radius, const std::string& fill) {
  const auto c = to_px(center);
  body_ += "<circle cx=\"" + num(c.x()) + "\" cy=\"" + num(c.y()) + "\" r=\"" + num(radius * scale_x()) +
           "\" fill=\"" + fill + "\"/>\n";
}

void Panel::dot(const Eigen::Vector2d& p, const std::string& fill, const std::string& label) {
  const auto c = to_px(p);
  body_ += "<circle cx=\"" + num(c.x()) + "\" cy=\"" + num(c.y()) + "\" r=\"4\" fill=\"" + fill + "\"/>\n";
  if (!label.empty())
    body_ += "<text x=\"" + num(c.x() + 6) + "\" y=\"" + num(c.y() - 6) + "\" font-size=\"11\">" + escape(label) + "</text>\n";
}

void Panel::hline(double y, const std::string& color, const std::string& label) {
  const auto a = to_px(Eigen::Vector2d(xr_[0], y)), b = to_px(Eigen::Vector2d(xr_[1], y));
  body_ += "<line x1=\"" + num(a.x()) + "\" y1=\"" + num(a.y()) + "\" x2=\"" + num(b.x()) + "\" y2=\"" + num(b.y()) +
           "\" stroke=\"" + color + "\" stroke-dasharray=\"5,4\"/>\n";
  legend(label, color);
}

void Panel::legend(const std::string& label, const std::string& color) { legend_.emplace_back(label, color); }

void Panel::colorbar(double vmin, double vmax, const std::string& label) {
  const double bx = x_ + w_ + 12, bh = h_ * 0.8, by = y_ + 0.1 * h_;
  for (int i = 0; i < 20; ++i)
    body_ += "<rect x=\"" + num(bx) + "\" y=\"" + num(by + bh * (19 - i) / 20.0) + "\" width=\"10\" height=\"" +
             num(bh / 20.0 + 0.5) + "\" fill=\"" + scale_color(i / 19.0) + "\"/>\n";
  body_ += "<text x=\"" + num(bx + 14) + "\" y=\"" + num(by + 4) + "\" font-size=\"10\">" + num(vmax) + "</text>\n";
  body_ += "<text x=\"" + num(bx + 14) + "\" y=\"" + num(by + bh) + "\" font-size=\"10\">" + num(vmin) + "</text>\n";
  body_ += "<text x=\"" + num(bx) + "\" y=\"" + num(by - 6) + "\" font-size=\"10\">" + escape(label) + "</text>\n";
}

std::string Panel::svg() const {
  std::ostringstream s;
  s << "<rect x=\"" << num(x_) << "\" y=\"" << num(y_) << "\" width=\"" << num(w_) << "\" height=\"" << num(h_)
    << "\" fill=\"white\" stroke=\"#444\"/>\n";
  const double sx = tick_step(xr_[1] - xr_[0]), sy = tick_step(yr_[1] - yr_[0]);
  for (double v = std::ceil(xr_[0] / sx) * sx; v <= xr_[1] + 1e-9; v += sx) {
    const auto p = to_px(Eigen::Vector2d(v, yr_[0]));
    s << "<line x1=\"" << num(p.x()) << "\" y1=\"" << num(y_) << "\" x2=\"" << num(p.x()) << "\" y2=\"" << num(y_ + h_)
      << "\" stroke=\"#eee\"/>\n<text x=\"" << num(p.x()) << "\" y=\"" << num(y_ + h_ + 14)
      << "\" font-size=\"10\" text-anchor=\"middle\">" << num(v) << "</text>\n";
  }
  for (double v = std::ceil(yr_[0] / sy) * sy; v <= yr_[1] + 1e-9; v += sy) {
    const auto p = to_px(Eigen::Vector2d(xr_[0], v));
    s << "<line x1=\"" << num(x_) << "\" y1=\"" << num(p.y()) << "\" x2=\"" << num(x_ + w_) << "\" y2=\"" << num(p.y())
      << "\" stroke=\"#eee\"/>\n<text x=\"" << num(x_ - 4) << "\" y=\"" << num(p.y() + 3)
      << "\" font-size=\"10\" text-anchor=\"end\">" << num(v) << "</text>\n";
  }
  s << body_;
  s << "<text x=\"" << num(x_ + w_ / 2) << "\" y=\"" << num(y_ - 8) << "\" font-size=\"13\" text-anchor=\"middle\">"
    << escape(title_) << "</text>\n";
  s << "<text x=\"" << num(x_ + w_ / 2) << "\" y=\"" << num(y_ + h_ + 30) << "\" font-size=\"11\" text-anchor=\"middle\">"
    << escape(x_label_) << "</text>\n";
  s << "<text transform=\"translate(" << num(x_ - 36) << "," << num(y_ + h_ / 2)
    << ") rotate(-90)\" font-size=\"11\" text-anchor=\"middle\">" << escape(y_label_) << "</text>\n";
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const double ly = y_ + 14 + 14.0 * static_cast<double>(i);
    s << "<line x1=\"" << num(x_ + 8) << "\" y1=\"" << num(ly - 4) << "\" x2=\"" << num(x_ + 24) << "\" y2=\""
      << num(ly - 4) << "\" stroke=\"" << legend_[i].second << "\" stroke-width=\"2\"/>\n<text x=\"" << num(x_ + 28)
      << "\" y=\"" << num(ly) << "\" font-size=\"10\">" << escape(legend_[i].first) << "</text>\n";
  }
  return s.str();
}

std::string Figure::svg() const {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w_) << "\" height=\"" << num(h_)
    << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << num(w_ / 2) << "\" y=\"20\" font-size=\"15\" text-anchor=\"middle\">" << escape(title_)
    << "</text>\n";
  for (const Panel& p : panels_) s << p.svg();
  s << "</svg>\n";
  return s.str();
}

bool Figure::write(const std::string& path) const {
  std::ofstream out(path);
  out << svg();
  return static_cast<bool>(out);
}

}  // namespace flockxr::plot
