#include "gl_api.hpp"

#include <cstdio>
#include <string>

#include "common/error.hpp"

namespace capsim::render::gl {

#define CAPSIM_GL_DEFINE(type, name) type name = nullptr;
CAPSIM_GL_FUNCTIONS(CAPSIM_GL_DEFINE)
#undef CAPSIM_GL_DEFINE

void load_gl_api(ProcLoader loader) {
// `name` is pasted into identifiers and strings, so it cannot be parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define CAPSIM_GL_LOAD(type, name)                   \
  name = reinterpret_cast<type>(loader("gl" #name)); \
  if (!name) throw Error("OpenGL driver lacks gl" #name " (need OpenGL 4.5 core, OSMesa)");
  CAPSIM_GL_FUNCTIONS(CAPSIM_GL_LOAD)
  // NOLINTEND(bugprone-macro-parentheses)
#undef CAPSIM_GL_LOAD
}

void check_gl(const char* what) {
  const GLenum e = GetError();
  if (e == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", unsigned(e));
  throw Error(std::string("OpenGL error ") + code + " during " + what);
}

}  // namespace capsim::render::gl
