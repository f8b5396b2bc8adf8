#include "gl_context.hpp"

#include <GL/osmesa.h>

#include <cstdlib>
#include <string>

#include "common/error.hpp"
#include "gl_api.hpp"

namespace capsim::render {
namespace {

// Mesa reads these when the first context is created. A fixed thread count and
// driver keep the images the same from run to run (the tests check the bytes).
void configure_mesa() {
  setenv("LP_NUM_THREADS", std::to_string(kDefaultLlvmpipeThreads).c_str(), 0);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
}

gl::ProcLoader osmesa_loader() {
  return [](const char* name) { return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(name)); };
}

}  // namespace

GlContext::GlContext() : buffer_(4 * 4 * 4) {
  configure_mesa();
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context_) throw Error("cannot create an OpenGL 4.5 core context with OSMesa (is libosmesa6 installed?)");
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    throw Error("cannot make the OSMesa context current");
  }
  try {
    gl::load_gl_api(osmesa_loader());
  } catch (...) {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    throw;
  }
}

GlContext::~GlContext() {
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

std::string GlContext::renderer() const {
  const auto* s = reinterpret_cast<const char*>(gl::GetString(GL_RENDERER));
  return s ? s : "unknown";
}

}  // namespace capsim::render
