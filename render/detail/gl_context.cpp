#include "render/detail/gl_context.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace uavplan::render::detail {

GlContext::GlContext(int width_px, int height_px) : width_(width_px), height_(height_px) {
  if (width_px < 1 || height_px < 1 || width_px > 16384 || height_px > 16384) {
    throw std::invalid_argument("GL frame size must be in [1, 16384] px, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  // llvmpipe reads LP_NUM_THREADS when the first context is created.
  ::setenv("LP_NUM_THREADS", "1", 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (ctx == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  buffer_.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4, 0);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesaMakeCurrent failed for " + std::to_string(width_px) + "x" +
                             std::to_string(height_px));
  }
  ctx_ = ctx;
}

GlContext::~GlContext() {
  if (ctx_ != nullptr) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
  }
}

std::vector<std::uint8_t> GlContext::read_rgba_top_down() const {
  glFinish();
  // OSMesa's buffer is bottom-up (row 0 is the bottom of the image).
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> out(buffer_.size());
  for (int y = 0; y < height_; ++y) {
    std::memcpy(out.data() + static_cast<std::size_t>(y) * row,
                buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  }
  return out;
}

}  // namespace uavplan::render::detail
