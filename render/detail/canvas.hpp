// render/detail/canvas — a thin RAII layer over cairo for the figures and the 3D overlay: an
// ARGB32 surface, text with alignment, atomic PNG output, and a small matplotlib-like axes
// (nice ticks, linear or log scale, grid, labels), legends and colour bars.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "render/render.hpp"

namespace uavplan::render::detail {

using Color = render::Color;

/// matplotlib's tab10 cycle.
Color tab10(int i);

/// Throws std::invalid_argument unless 16 ≤ w, h ≤ 16384.
void check_size(int width_px, int height_px, const char* what);

/// A point in pixels (x right, y down).
struct Point {
  double x{0}, y{0};
};

/// An ARGB32 cairo surface and its context.
class Canvas {
 public:
  Canvas(int width_px, int height_px);
  /// Wraps existing premultiplied ARGB32 data (row stride = 4·width); the data must outlive it.
  Canvas(unsigned char* argb32, int width_px, int height_px);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  int width() const { return width_; }
  int height() const { return height_; }

  void set_color(const Color& c) const;
  void fill_background(const Color& c) const;
  /// Font size in pixels; bold or normal "DejaVu Sans".
  void font(double size_px, bool bold = false) const;
  /// Width of a string in the current font.
  double text_width(const std::string& s) const;
  /// Draws s with its anchor at (x, y): ax = 0 left, 0.5 centre, 1 right; ay = 0 top, 0.5 middle
  /// (of the cap height), 1 baseline. angle_rad rotates about the anchor (counter-clockwise
  /// when negative, as cairo's y points down).
  void text(const std::string& s, double x, double y, double ax, double ay,
            double angle_rad = 0.0) const;

  // Shapes: each adds to cairo's current path (a new sub-path; none joins the previous one
  // unless said), which fill / stroke / fill_and_stroke then paint and clear.
  void rect(double x, double y, double w, double h) const;
  void circle(double x, double y, double r) const;
  void line(double x0, double y0, double x1, double y1) const;
  /// An open line through the points (nothing for none).
  void polyline(std::span<const Point> pts) const;
  /// A closed polygon through the points.
  void polygon(std::span<const Point> pts) const;
  void polygon(std::initializer_list<Point> pts) const;
  void fill(const Color& c) const;
  /// keep_path: the path stays for another stroke (a halo under a thinner line).
  void stroke(const Color& c, double width_px, bool keep_path = false) const;
  /// Fills the path, then outlines the same path.
  void fill_and_stroke(const Color& fill, const Color& edge, double width_px) const;
  /// Dashes (on, off in pixels) for the following strokes; solid() ends them.
  void dash(double on_px, double off_px) const;
  void solid() const;
  /// An RGB image (0x00RRGGBB per pixel, row-major, w × h) stretched over the pixel box
  /// (x, y, box_w, box_h), each image pixel a sharp rectangle (nearest neighbour).
  void image(std::span<const std::uint32_t> rgb, int w, int h, double x, double y, double box_w,
             double box_h) const;

  /// Writes the PNG to png via a temporary file in the same folder and a rename.
  void write_png(const std::filesystem::path& png) const;

 private:
  cairo_surface_t* surface_{nullptr};
  cairo_t* cr_{nullptr};
  int width_{0};
  int height_{0};
};

/// Round tick values covering [lo, hi] (about target of them).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// A tick label without trailing zeros.
std::string tick_label(double v);

/// A 2D data → pixel mapping inside a pixel box, with matplotlib-like decoration.
struct Axes {
  double left{0}, top{0}, right{0}, bottom{0};  ///< pixel box of the plotting area
  double xmin{0}, xmax{1}, ymin{0}, ymax{1};
  bool log_y{false};

  double px(double x) const;
  double py(double y) const;
  /// Clips subsequent drawing to the plotting area (cairo_save is the caller's).
  void clip(const Canvas& c) const;
  /// Light grid, frame, ticks, tick labels, axis labels. For log_y, decades as ticks.
  void decorate(const Canvas& c, const std::string& xlabel, const std::string& ylabel,
                const std::vector<double>& xticks, const std::vector<double>& yticks) const;
};

/// What a legend row shows before its label.
enum class LegendKind { line, dashed_line, marker, patch, band_line };
struct LegendEntry {
  std::string label;
  Color color;
  LegendKind kind{LegendKind::line};
  Color edge{0, 0, 0, 0};  ///< outline for patches/markers (a = 0: none)
};

/// A framed legend box with its top-left (ax = 0) or top-right (ax = 1) corner at (x, y).
/// Returns its height.
double draw_legend(const Canvas& c, const std::vector<LegendEntry>& entries, double x, double y,
                   double ax, double font_px);

/// A vertical colour bar in the box (left, top, w, h): value vmin at the bottom, vmax at the top,
/// colored by cmap(t), t in [0, 1]; ticks and a rotated label on its right.
void draw_colorbar(const Canvas& c, double left, double top, double w, double h, double vmin,
                   double vmax, const std::function<Rgb8(double)>& cmap, const std::string& label,
                   double font_px, const std::vector<double>& ticks);

/// The title at the top centre of the canvas.
void draw_title(const Canvas& c, const std::string& title, double y, double font_px);

}  // namespace uavplan::render::detail
