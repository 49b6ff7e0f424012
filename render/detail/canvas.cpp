#include "render/detail/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include "util/atomic_write.hpp"

namespace uavplan::render::detail {

Color tab10(int i) {
  static constexpr std::array<Rgb8, 10> k{{{31, 119, 180},
                                           {255, 127, 14},
                                           {44, 160, 44},
                                           {214, 39, 40},
                                           {148, 103, 189},
                                           {140, 86, 75},
                                           {227, 119, 194},
                                           {127, 127, 127},
                                           {188, 189, 34},
                                           {23, 190, 207}}};
  return Color::of(k[static_cast<std::size_t>(((i % 10) + 10) % 10)]);
}

void check_size(int width_px, int height_px, const char* what) {
  if (width_px < 16 || height_px < 16 || width_px > 16384 || height_px > 16384) {
    throw std::invalid_argument(std::string(what) + ": image size must be in [16, 16384] px, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
}

Canvas::Canvas(int width_px, int height_px) : width_(width_px), height_(height_px) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_);
    throw std::runtime_error("cairo: cannot create a " + std::to_string(width_px) + "x" +
                             std::to_string(height_px) + " surface");
  }
  cr_ = cairo_create(surface_);
}

Canvas::Canvas(unsigned char* argb32, int width_px, int height_px)
    : width_(width_px), height_(height_px) {
  surface_ = cairo_image_surface_create_for_data(argb32, CAIRO_FORMAT_ARGB32, width_px, height_px,
                                                 4 * width_px);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_);
    throw std::runtime_error("cairo: cannot wrap the GL frame");
  }
  cairo_surface_mark_dirty(surface_);
  cr_ = cairo_create(surface_);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::set_color(const Color& c) const { cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a); }

void Canvas::fill_background(const Color& c) const {
  cairo_save(cr_);
  set_color(c);
  cairo_paint(cr_);
  cairo_restore(cr_);
}

void Canvas::font(double size_px, bool bold) const {
  cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size_px);
}

double Canvas::text_width(const std::string& s) const {
  cairo_text_extents_t e;
  cairo_text_extents(cr_, s.c_str(), &e);
  return e.x_advance;
}

void Canvas::text(const std::string& s, double x, double y, double ax, double ay,
                  double angle_rad) const {
  cairo_text_extents_t e;
  cairo_text_extents(cr_, s.c_str(), &e);
  cairo_font_extents_t fe;
  cairo_font_extents(cr_, &fe);
  // Cap height ~ 0.72 em for DejaVu Sans: middle alignment uses it, not the glyphs' own extents,
  // so that labels of different strings line up.
  const double cap = 0.72 * fe.ascent / 0.928;
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, angle_rad);
  cairo_move_to(cr_, -ax * e.x_advance, cap * (1.0 - ay));
  cairo_show_text(cr_, s.c_str());
  cairo_restore(cr_);
  cairo_new_path(cr_);  // show_text leaves a current point: later arcs must not join it
}

void Canvas::rect(double x, double y, double w, double h) const {
  cairo_rectangle(cr_, x, y, w, h);
}

void Canvas::circle(double x, double y, double r) const {
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, x, y, r, 0, 2 * M_PI);
}

void Canvas::line(double x0, double y0, double x1, double y1) const {
  cairo_move_to(cr_, x0, y0);
  cairo_line_to(cr_, x1, y1);
}

void Canvas::polyline(std::span<const Point> pts) const {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i == 0) {
      cairo_move_to(cr_, pts[i].x, pts[i].y);
    } else {
      cairo_line_to(cr_, pts[i].x, pts[i].y);
    }
  }
}

void Canvas::polygon(std::span<const Point> pts) const {
  polyline(pts);
  cairo_close_path(cr_);
}

void Canvas::polygon(std::initializer_list<Point> pts) const {
  polygon(std::span<const Point>(pts.begin(), pts.size()));
}

void Canvas::fill(const Color& c) const {
  set_color(c);
  cairo_fill(cr_);
}

void Canvas::stroke(const Color& c, double width_px, bool keep_path) const {
  set_color(c);
  cairo_set_line_width(cr_, width_px);
  if (keep_path) {
    cairo_stroke_preserve(cr_);
  } else {
    cairo_stroke(cr_);
  }
}

void Canvas::fill_and_stroke(const Color& fill, const Color& edge, double width_px) const {
  set_color(fill);
  cairo_fill_preserve(cr_);
  stroke(edge, width_px);
}

void Canvas::dash(double on_px, double off_px) const {
  const double d[] = {on_px, off_px};
  cairo_set_dash(cr_, d, 2, 0);
}

void Canvas::solid() const { cairo_set_dash(cr_, nullptr, 0, 0); }

void Canvas::image(std::span<const std::uint32_t> rgb, int w, int h, double x, double y,
                   double box_w, double box_h) const {
  if (w <= 0 || h <= 0 || rgb.size() != static_cast<std::size_t>(w) * h) {
    throw std::invalid_argument("Canvas::image: pixel count is not w * h");
  }
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int j = 0; j < h; ++j) {
    std::memcpy(data + static_cast<std::ptrdiff_t>(j) * stride,
                rgb.data() + static_cast<std::ptrdiff_t>(j) * w, 4 * static_cast<std::size_t>(w));
  }
  cairo_surface_mark_dirty(img);
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_scale(cr_, box_w / w, box_h / h);
  cairo_set_source_surface(cr_, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_NEAREST);
  cairo_paint(cr_);
  cairo_restore(cr_);
  cairo_surface_destroy(img);
}

void Canvas::write_png(const std::filesystem::path& png) const {
  cairo_surface_flush(surface_);
  // Encode in memory, then one atomic write: two renders of the same path never interleave.
  std::string bytes;
  const cairo_write_func_t append = [](void* closure, const unsigned char* data,
                                       unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface_, append, &bytes);
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot encode " + png.string() + ": " + cairo_status_to_string(st));
  }
  util::write_file_atomic(png, bytes);
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo) || target < 1) return out;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step) {
    out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    if (out.size() > 100) break;
  }
  return out;
}

std::string tick_label(double v) {
  char buf[64];
  if (v != 0.0 && (std::abs(v) >= 1e6 || std::abs(v) < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.0e", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4f", v);
    std::string s = buf;
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
  }
  return buf;
}

double Axes::px(double x) const { return left + (x - xmin) / (xmax - xmin) * (right - left); }

double Axes::py(double y) const {
  if (log_y) {
    const double l = std::log10(std::max(y, ymin));
    return bottom - (l - std::log10(ymin)) / (std::log10(ymax) - std::log10(ymin)) * (bottom - top);
  }
  return bottom - (y - ymin) / (ymax - ymin) * (bottom - top);
}

void Axes::clip(const Canvas& c) const {
  cairo_rectangle(c.cr(), left, top, right - left, bottom - top);
  cairo_clip(c.cr());
}

void Axes::decorate(const Canvas& c, const std::string& xlabel, const std::string& ylabel,
                    const std::vector<double>& xticks, const std::vector<double>& yticks) const {
  cairo_t* cr = c.cr();
  const double fs = std::max(10.0, (bottom - top) / 38.0);
  cairo_save(cr);
  // Grid (light, behind the data: the caller draws data afterwards).
  cairo_set_line_width(cr, 1.0);
  c.set_color({0.88, 0.88, 0.88, 1});
  for (double x : xticks) {
    const double X = std::round(px(x)) + 0.5;
    cairo_move_to(cr, X, top);
    cairo_line_to(cr, X, bottom);
  }
  for (double y : yticks) {
    const double Y = std::round(py(y)) + 0.5;
    cairo_move_to(cr, left, Y);
    cairo_line_to(cr, right, Y);
  }
  cairo_stroke(cr);
  // Frame.
  c.set_color({0.15, 0.15, 0.15, 1});
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  // Ticks and labels.
  c.font(fs);
  for (double x : xticks) {
    const double X = std::round(px(x)) + 0.5;
    cairo_move_to(cr, X, bottom);
    cairo_line_to(cr, X, bottom + 5);
    cairo_stroke(cr);
    c.text(tick_label(x), X, bottom + 8, 0.5, 0.0);
  }
  double max_w = 0;
  for (double y : yticks) {
    const double Y = std::round(py(y)) + 0.5;
    cairo_move_to(cr, left - 5, Y);
    cairo_line_to(cr, left, Y);
    cairo_stroke(cr);
    std::string lab = tick_label(y);
    if (log_y) {
      const double e = std::round(std::log10(y));
      lab = "1e" + tick_label(e);
    }
    max_w = std::max(max_w, c.text_width(lab));
    c.text(lab, left - 8, Y, 1.0, 0.5);
  }
  c.font(fs * 1.1);
  c.text(xlabel, 0.5 * (left + right), bottom + 14 + 1.9 * fs, 0.5, 0.0);
  c.text(ylabel, left - 16 - max_w - 0.4 * fs, 0.5 * (top + bottom), 0.5, 1.0, -M_PI / 2);
  cairo_restore(cr);
}

double draw_legend(const Canvas& c, const std::vector<LegendEntry>& entries, double x, double y,
                   double ax, double font_px) {
  cairo_t* cr = c.cr();
  cairo_save(cr);
  c.font(font_px);
  double w = 0;
  for (const auto& e : entries) w = std::max(w, c.text_width(e.label));
  const double row = 1.55 * font_px;
  const double sym = 2.0 * font_px;
  const double pad = 0.6 * font_px;
  const double box_w = pad + sym + 0.6 * font_px + w + pad;
  const double box_h = pad + row * static_cast<double>(entries.size()) + pad * 0.5;
  const double x0 = x - ax * box_w;
  cairo_rectangle(cr, x0, y, box_w, box_h);
  c.set_color({1, 1, 1, 0.88});
  cairo_fill_preserve(cr);
  c.set_color({0.8, 0.8, 0.8, 1});
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  double yy = y + pad + 0.5 * row;
  for (const auto& e : entries) {
    const double sx = x0 + pad;
    switch (e.kind) {
      case LegendKind::line:
      case LegendKind::dashed_line:
      case LegendKind::band_line:
        if (e.kind == LegendKind::band_line) {
          cairo_rectangle(cr, sx, yy - 0.4 * font_px, sym, 0.8 * font_px);
          c.set_color(e.color.with_alpha(0.25));
          cairo_fill(cr);
        }
        if (e.kind == LegendKind::dashed_line) {
          const double d[] = {5.0, 3.0};
          cairo_set_dash(cr, d, 2, 0);
        }
        cairo_move_to(cr, sx, yy);
        cairo_line_to(cr, sx + sym, yy);
        c.set_color(e.color);
        cairo_set_line_width(cr, 2.2);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        break;
      case LegendKind::marker:
        cairo_new_path(cr);
        cairo_arc(cr, sx + 0.5 * sym, yy, 0.38 * font_px, 0, 2 * M_PI);
        c.set_color(e.color);
        cairo_fill_preserve(cr);
        c.set_color(e.edge.a > 0 ? e.edge : Color{0, 0, 0, 1});
        cairo_set_line_width(cr, 1.2);
        cairo_stroke(cr);
        break;
      case LegendKind::patch:
        cairo_rectangle(cr, sx, yy - 0.45 * font_px, sym, 0.9 * font_px);
        c.set_color(e.color);
        cairo_fill_preserve(cr);
        if (e.edge.a > 0) {
          c.set_color(e.edge);
          cairo_set_line_width(cr, 1.5);
          cairo_stroke(cr);
        } else {
          cairo_new_path(cr);
        }
        break;
    }
    c.set_color({0.1, 0.1, 0.1, 1});
    c.text(e.label, sx + sym + 0.6 * font_px, yy, 0.0, 0.5);
    yy += row;
  }
  cairo_restore(cr);
  return box_h;
}

void draw_colorbar(const Canvas& c, double left, double top, double w, double h, double vmin,
                   double vmax, const std::function<Rgb8(double)>& cmap, const std::string& label,
                   double font_px, const std::vector<double>& ticks) {
  cairo_t* cr = c.cr();
  cairo_save(cr);
  const int n = std::max(2, static_cast<int>(h));
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / n;  // bottom → top
    c.set_color(Color::of(cmap(t)));
    const double y1 = top + h - h * (i + 1) / n;
    cairo_rectangle(cr, left, y1, w, h / n + 0.6);
    cairo_fill(cr);
  }
  c.set_color({0.15, 0.15, 0.15, 1});
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, w, h);
  cairo_stroke(cr);
  c.font(font_px);
  double max_w = 0;
  for (double v : ticks) {
    if (v < vmin - 1e-9 || v > vmax + 1e-9) continue;
    const double Y = top + h - (v - vmin) / (vmax - vmin) * h;
    cairo_move_to(cr, left + w, Y);
    cairo_line_to(cr, left + w + 4, Y);
    cairo_stroke(cr);
    const std::string s = tick_label(v);
    max_w = std::max(max_w, c.text_width(s));
    c.text(s, left + w + 7, Y, 0.0, 0.5);
  }
  c.text(label, left + w + 14 + max_w + 0.4 * font_px, top + 0.5 * h, 0.5, 1.0, -M_PI / 2);
  cairo_restore(cr);
}

void draw_title(const Canvas& c, const std::string& title, double y, double font_px) {
  cairo_save(c.cr());
  c.font(font_px, true);
  const double fit = (c.width() - 16.0) / std::max(1.0, c.text_width(title));
  if (fit < 1.0) c.font(font_px * fit, true);  // long titles shrink instead of being cut
  c.set_color({0.1, 0.1, 0.1, 1});
  c.text(title, 0.5 * c.width(), y, 0.5, 0.5);
  cairo_restore(c.cr());
}

}  // namespace uavplan::render::detail
