// render/detail/scene — what the 3D image draws, as plain coloured primitives in model space
// (world metres with heights already scaled), and the one function that turns a scene into
// pixels with the current GL context. Shading is computed here on the CPU (flat, one light),
// so the GL side needs nothing but coloured triangles and lines: easy to port to another
// context (EGL surfaceless) or to core-profile GL.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "render/render.hpp"

namespace uavplan::render::detail {

struct Rgba {
  float r{0}, g{0}, b{0}, a{1};
  static Rgba of(Rgb8 c, float alpha = 1.0f) {
    return {static_cast<float>(c.r) / 255.0f, static_cast<float>(c.g) / 255.0f,
            static_cast<float>(c.b) / 255.0f, alpha};
  }
};

struct Vertex {
  Eigen::Vector3f p{0, 0, 0};
  Rgba c;
};

/// A line strip of a given width in pixels with round joints, optionally with a dark outline.
struct Strip {
  std::vector<Vertex> v;
  float width_px{4.0f};
  float outline_px{0.0f};  ///< extra width of a dark outline drawn below it (0: none)
};

struct Scene {
  Rgba background;
  std::vector<Vertex> ground;        ///< triangles, drawn first with a polygon offset
  std::vector<Vertex> ground_lines;  ///< line pairs on the ground (grid)
  float ground_line_px{1.0f};
  std::vector<Strip> ground_strips;  ///< strips on the ground (shadows), before solids
  std::vector<Vertex> opaque;        ///< triangles
  std::vector<Vertex> translucent;   ///< triangles, sorted back to front, no depth writes
  std::vector<Strip> strips;         ///< drawn last (over translucent surfaces)

  void add_triangle(std::vector<Vertex>& to, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                    const Eigen::Vector3f& c, Rgba color);
  void add_quad(std::vector<Vertex>& to, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                const Eigen::Vector3f& c, const Eigen::Vector3f& d, Rgba color);
  /// An axis-aligned box (model space), faces shaded by shade().
  void add_box(std::vector<Vertex>& to, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
               Rgba color);
  /// A vertical cylinder (n sides) from z0 to z1, shaded sides, flat top.
  void add_cylinder(std::vector<Vertex>& to, const Eigen::Vector2f& c, float radius, float z0,
                    float z1, int n, Rgba color, bool cap = true);
  /// A horizontal disc at height z.
  void add_disc(std::vector<Vertex>& to, const Eigen::Vector2f& c, float radius, float z, int n,
                Rgba color);
  /// An octahedron (a marker) centred at c with half-size r (horizontal) and rz (vertical).
  void add_octahedron(std::vector<Vertex>& to, const Eigen::Vector3f& c, float r, float rz,
                      Rgba color);
};

/// Flat shading of a face with outward normal n (model space): ambient + one directional light
/// from the south-west, high up. A face pointing straight up keeps shade_up() of its colour.
Rgba shade(Rgba color, const Eigen::Vector3f& n);
float shade_factor(const Eigen::Vector3f& n);

/// Draws the scene with the current GL context (viewport = the whole frame) using the given
/// projection and model-view matrices (column vectors, OpenGL conventions); line widths are
/// multiplied by pixel_scale (for supersampling).
void draw_scene(const Scene& scene, const Eigen::Matrix4d& projection,
                const Eigen::Matrix4d& modelview, int width_px, int height_px, float pixel_scale);

}  // namespace uavplan::render::detail
