#pragma once
// The OpenGL 4.5 core entry points the renderer uses, as function pointers
// in capsim::render::gl (gl::Clear for glClear, ...). libOSMesa exports only
// part of 4.5 as symbols (no direct-state-access functions), so all of them
// are fetched through OSMesaGetProcAddress by load_gl_api().
#include <GL/glcorearb.h>

#define CAPSIM_GL_FUNCTIONS(X)                                           \
  X(PFNGLGETSTRINGPROC, GetString)                                       \
  X(PFNGLGETERRORPROC, GetError)                                         \
  X(PFNGLVIEWPORTPROC, Viewport)                                         \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                     \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                     \
  X(PFNGLCLEARPROC, Clear)                                               \
  X(PFNGLENABLEPROC, Enable)                                             \
  X(PFNGLDISABLEPROC, Disable)                                           \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                       \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                   \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                                 \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                 \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                               \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                   \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                         \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                 \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                               \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                 \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                   \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                 \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                       \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                               \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                     \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                     \
  X(PFNGLPROGRAMUNIFORMMATRIX4FVPROC, ProgramUniformMatrix4fv)           \
  X(PFNGLPROGRAMUNIFORM1IPROC, ProgramUniform1i)                         \
  X(PFNGLPROGRAMUNIFORM2FPROC, ProgramUniform2f)                         \
  X(PFNGLPROGRAMUNIFORM3FPROC, ProgramUniform3f)                         \
  X(PFNGLCREATEVERTEXARRAYSPROC, CreateVertexArrays)                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                     \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                           \
  X(PFNGLENABLEVERTEXARRAYATTRIBPROC, EnableVertexArrayAttrib)           \
  X(PFNGLVERTEXARRAYATTRIBFORMATPROC, VertexArrayAttribFormat)           \
  X(PFNGLVERTEXARRAYATTRIBBINDINGPROC, VertexArrayAttribBinding)         \
  X(PFNGLVERTEXARRAYBINDINGDIVISORPROC, VertexArrayBindingDivisor)       \
  X(PFNGLVERTEXARRAYVERTEXBUFFERPROC, VertexArrayVertexBuffer)           \
  X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                               \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                               \
  X(PFNGLNAMEDBUFFERDATAPROC, NamedBufferData)                           \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                   \
  X(PFNGLCREATEFRAMEBUFFERSPROC, CreateFramebuffers)                     \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                     \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                           \
  X(PFNGLNAMEDFRAMEBUFFERRENDERBUFFERPROC, NamedFramebufferRenderbuffer) \
  X(PFNGLCHECKNAMEDFRAMEBUFFERSTATUSPROC, CheckNamedFramebufferStatus)   \
  X(PFNGLCREATERENDERBUFFERSPROC, CreateRenderbuffers)                   \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                   \
  X(PFNGLNAMEDRENDERBUFFERSTORAGEPROC, NamedRenderbufferStorage)

namespace capsim::render::gl {

#define CAPSIM_GL_DECLARE(type, name) extern type name;
CAPSIM_GL_FUNCTIONS(CAPSIM_GL_DECLARE)
#undef CAPSIM_GL_DECLARE

using ProcLoader = void (*(*)(const char* name))();

// Fills every pointer above through `loader` (prefixing "gl"); throws
// capsim::Error naming the first entry point the driver lacks.
void load_gl_api(ProcLoader loader);

// Throws capsim::Error("OpenGL error ... during WHAT") if glGetError reports one.
void check_gl(const char* what);

}  // namespace capsim::render::gl
