// render/detail/gl_context — the offscreen GL context as an RAII object. Today OSMesa (Mesa's
// software path, llvmpipe); Mesa removed OSMesa in 25.1, so nothing outside gl_context.cpp knows
// about it: an EGL-surfaceless implementation of the same class is the way forward.
#pragma once

#include <cstdint>
#include <vector>

namespace uavplan::render::detail {

/// A current GL context rendering into a width × height RGBA8 colour buffer with a 24-bit depth
/// buffer. Construction makes it current on this thread; destruction releases it. Throws
/// std::invalid_argument for bad sizes and std::runtime_error when the context cannot be made.
/// Sets LP_NUM_THREADS=1 (unless already set) before the first context so that llvmpipe's timing
/// is reproducible (its pixels are the same with any thread count).
class GlContext {
 public:
  GlContext(int width_px, int height_px);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// The colour buffer after glFinish, as RGBA8 rows from the top of the image down.
  std::vector<std::uint8_t> read_rgba_top_down() const;

 private:
  void* ctx_{nullptr};  ///< OSMesaContext
  std::vector<std::uint8_t> buffer_;
  int width_{0};
  int height_{0};
};

}  // namespace uavplan::render::detail
