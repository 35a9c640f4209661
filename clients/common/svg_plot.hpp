#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace flockxr::plot {

/// A colour from the viridis-like scale for t in [0, 1], as "#rrggbb".
std::string scale_color(double t);

/// One plot area with data coordinates, axes with ticks and labels.
class Panel {
 public:
  Panel(double x, double y, double w, double h, std::string title, Eigen::Vector2d x_range, Eigen::Vector2d y_range,
        std::string x_label, std::string y_label);

  void polyline(const std::vector<Eigen::Vector2d>& points, const std::string& color, double width = 1.5);
  /// A line whose segments take the colour of `values` scaled over [vmin, vmax].
  void colored_polyline(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double vmin,
                        double vmax, double width = 2.0);
  void rect(const Eigen::Vector2d& min, const Eigen::Vector2d& max, const std::string& fill);
  void circle(const Eigen::Vector2d& center, double radius, const std::string& fill);
  void dot(const Eigen::Vector2d& p, const std::string& fill, const std::string& label = "");
  void hline(double y, const std::string& color, const std::string& label);
  void legend(const std::string& label, const std::string& color);
  /// A colour bar for colored_polyline.
  void colorbar(double vmin, double vmax, const std::string& label);

  std::string svg() const;

 private:
  Eigen::Vector2d to_px(const Eigen::Vector2d& p) const;
  double scale_x() const;
  double scale_y() const;

  double x_, y_, w_, h_;
  std::string title_, x_label_, y_label_;
  Eigen::Vector2d xr_, yr_;
  std::string body_;
  std::vector<std::pair<std::string, std::string>> legend_;
};

/// A figure of panels written as one SVG file.
class Figure {
 public:
  Figure(double width, double height, std::string title) : w_(width), h_(height), title_(std::move(title)) {}
  Panel& add(Panel panel) {
    panels_.push_back(std::move(panel));
    return panels_.back();
  }
  std::string svg() const;
  /// Writes the figure; false when the file cannot be written.
  bool write(const std::string& path) const;

 private:
  double w_, h_;
  std::string title_;
  std::vector<Panel> panels_;
};

}  // namespace flockxr::plot
