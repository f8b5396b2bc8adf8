#pragma once
// One headless OpenGL 4.5 core context on OSMesa (llvmpipe). Create it once
// and reuse it for every frame of a sequence: creating a context compiles
// llvmpipe's state and costs far more than a frame.
#include <string>
#include <vector>

namespace capsim::render {

class GlContext {
 public:
  GlContext();  // makes the context current and loads gl_api; throws capsim::Error
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  std::string renderer() const;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  void* context_ = nullptr;            // OSMesaContext
  std::vector<unsigned char> buffer_;  // tiny default framebuffer; frames go to an FBO
};

// llvmpipe's rasteriser thread count used when LP_NUM_THREADS is not set.
inline constexpr int kDefaultLlvmpipeThreads = 2;

}  // namespace capsim::render
