#include "render/detail/scene.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace uavplan::render::detail {

namespace {

/// The angle of corner i of a regular n-gon (radians), for the cylinder walls and discs.
float fan_angle(int i, int n) {
  return 2.0f * static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(n);
}

}  // namespace

float shade_factor(const Eigen::Vector3f& n) {
  // Light from the south-west, 55° above the horizon: tops bright, south/west walls lit,
  // north/east walls in the shade, so that boxes read as boxes from both cameras.
  static const Eigen::Vector3f light = Eigen::Vector3f(-0.45f, -0.35f, 0.82f).normalized();
  const float d = std::max(0.0f, n.normalized().dot(light));
  return 0.45f + 0.55f * d;
}

Rgba shade(Rgba color, const Eigen::Vector3f& n) {
  const float f = shade_factor(n);
  return {color.r * f, color.g * f, color.b * f, color.a};
}

void Scene::add_triangle(std::vector<Vertex>& to, const Eigen::Vector3f& a,
                         const Eigen::Vector3f& b, const Eigen::Vector3f& c, Rgba color) {
  to.push_back({a, color});
  to.push_back({b, color});
  to.push_back({c, color});
}

void Scene::add_quad(std::vector<Vertex>& to, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                     const Eigen::Vector3f& c, const Eigen::Vector3f& d, Rgba color) {
  add_triangle(to, a, b, c, color);
  add_triangle(to, a, c, d, color);
}

void Scene::add_box(std::vector<Vertex>& to, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                    Rgba color) {
  const float x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  using V = Eigen::Vector3f;
  add_quad(to, V(x0, y0, z1), V(x1, y0, z1), V(x1, y1, z1), V(x0, y1, z1),
           shade(color, V(0, 0, 1)));
  add_quad(to, V(x0, y0, z0), V(x1, y0, z0), V(x1, y0, z1), V(x0, y0, z1),
           shade(color, V(0, -1, 0)));
  add_quad(to, V(x1, y1, z0), V(x0, y1, z0), V(x0, y1, z1), V(x1, y1, z1),
           shade(color, V(0, 1, 0)));
  add_quad(to, V(x0, y1, z0), V(x0, y0, z0), V(x0, y0, z1), V(x0, y1, z1),
           shade(color, V(-1, 0, 0)));
  add_quad(to, V(x1, y0, z0), V(x1, y1, z0), V(x1, y1, z1), V(x1, y0, z1),
           shade(color, V(1, 0, 0)));
  add_quad(to, V(x0, y1, z0), V(x1, y1, z0), V(x1, y0, z0), V(x0, y0, z0),
           shade(color, V(0, 0, -1)));
}

void Scene::add_cylinder(std::vector<Vertex>& to, const Eigen::Vector2f& c, float radius, float z0,
                         float z1, int n, Rgba color, bool cap) {
  for (int i = 0; i < n; ++i) {
    const float a0 = fan_angle(i, n);
    const float a1 = fan_angle(i + 1, n);
    const Eigen::Vector2f p0 = c + radius * Eigen::Vector2f(std::cos(a0), std::sin(a0));
    const Eigen::Vector2f p1 = c + radius * Eigen::Vector2f(std::cos(a1), std::sin(a1));
    const float am = 0.5f * (a0 + a1);
    add_quad(to, {p0.x(), p0.y(), z0}, {p1.x(), p1.y(), z0}, {p1.x(), p1.y(), z1},
             {p0.x(), p0.y(), z1}, shade(color, {std::cos(am), std::sin(am), 0.0f}));
    if (cap) {
      add_triangle(to, {c.x(), c.y(), z1}, {p0.x(), p0.y(), z1}, {p1.x(), p1.y(), z1},
                   shade(color, {0, 0, 1}));
    }
  }
}

void Scene::add_disc(std::vector<Vertex>& to, const Eigen::Vector2f& c, float radius, float z,
                     int n, Rgba color) {
  for (int i = 0; i < n; ++i) {
    const float a0 = fan_angle(i, n);
    const float a1 = fan_angle(i + 1, n);
    add_triangle(to, {c.x(), c.y(), z},
                 {c.x() + radius * std::cos(a0), c.y() + radius * std::sin(a0), z},
                 {c.x() + radius * std::cos(a1), c.y() + radius * std::sin(a1), z}, color);
  }
}

void Scene::add_octahedron(std::vector<Vertex>& to, const Eigen::Vector3f& c, float r, float rz,
                           Rgba color) {
  const Eigen::Vector3f top = c + Eigen::Vector3f(0, 0, rz), bot = c - Eigen::Vector3f(0, 0, rz);
  const Eigen::Vector3f e[4] = {c + Eigen::Vector3f(r, 0, 0), c + Eigen::Vector3f(0, r, 0),
                                c + Eigen::Vector3f(-r, 0, 0), c + Eigen::Vector3f(0, -r, 0)};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3f& a = e[i];
    const Eigen::Vector3f& b = e[(i + 1) % 4];
    const Eigen::Vector3f nu = (a - top).cross(b - top);
    add_triangle(to, top, a, b, shade(color, nu));
    const Eigen::Vector3f nd = (b - bot).cross(a - bot);
    add_triangle(to, bot, b, a, shade(color, nd));
  }
}

namespace {

void load(GLenum mode, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();
  glMatrixMode(mode);
  glLoadMatrixf(f.data());  // Eigen is column-major, as GL expects
}

void draw_vertices(const std::vector<Vertex>& v, GLenum mode) {
  if (v.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].p);
  glColorPointer(4, GL_FLOAT, sizeof(Vertex), &v[0].c);
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void draw_strip(const std::vector<Vertex>& v, float width_px) {
  glLineWidth(width_px);
  draw_vertices(v, GL_LINE_STRIP);
  // Round joints: smooth points of the same width at every vertex.
  glPointSize(width_px);
  draw_vertices(v, GL_POINTS);
}

}  // namespace

void draw_scene(const Scene& scene, const Eigen::Matrix4d& projection,
                const Eigen::Matrix4d& modelview, int width_px, int height_px, float pixel_scale) {
  glViewport(0, 0, width_px, height_px);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load(GL_PROJECTION, projection);
  load(GL_MODELVIEW, modelview);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  // 1. Ground pushed back a little so that grid lines and footprints on it win the depth test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  draw_vertices(scene.ground, GL_TRIANGLES);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glLineWidth(scene.ground_line_px * pixel_scale);
  draw_vertices(scene.ground_lines, GL_LINES);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (const Strip& s : scene.ground_strips) {
    glLineWidth(s.width_px * pixel_scale);
    draw_vertices(s.v, GL_LINE_STRIP);
  }
  glDisable(GL_BLEND);

  // 2. Opaque solids.
  draw_vertices(scene.opaque, GL_TRIANGLES);

  // 3. Translucent surfaces, back to front by their centroid's eye depth, without depth writes.
  if (!scene.translucent.empty()) {
    const std::size_t n = scene.translucent.size() / 3;
    std::vector<double> depth(n);
    const Eigen::RowVector4d zrow = modelview.row(2);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < 3; ++k) c += scene.translucent[3 * i + k].p.cast<double>();
      c /= 3.0;
      depth[i] = zrow.dot(c.homogeneous());
    }
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Eye z is negative in front of the camera: most negative (farthest) first. Stable for
    // determinism on ties.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
    std::vector<Vertex> sorted;
    sorted.reserve(scene.translucent.size());
    for (std::size_t i : order) {
      for (std::size_t k = 0; k < 3; ++k) sorted.push_back(scene.translucent[3 * i + k]);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    draw_vertices(sorted, GL_TRIANGLES);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  // 4. Strips last: the trajectory stays readable through translucent discs and zones, and is
  //    still hidden by solids in front of it.
  glEnable(GL_POINT_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (const Strip& s : scene.strips) {
    if (s.outline_px > 0.0f) {
      std::vector<Vertex> dark = s.v;
      for (auto& v : dark) v.c = {0.08f, 0.08f, 0.10f, 1.0f};
      draw_strip(dark, (s.width_px + s.outline_px) * pixel_scale);
    }
    draw_strip(s.v, s.width_px * pixel_scale);
  }
  glDisable(GL_BLEND);
  glDisable(GL_POINT_SMOOTH);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    throw std::runtime_error("GL error " + std::to_string(err) + " while drawing the scene");
  }
}

}  // namespace uavplan::render::detail
