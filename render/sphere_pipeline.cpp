#include "sphere_pipeline.hpp"

#include <string>

#include "common/error.hpp"
#include "gl_api.hpp"
#include "sphere_shaders.hpp"

namespace capsim::render {
namespace {

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = gl::CreateShader(kind);
  gl::ShaderSource(s, 1, &source, nullptr);
  gl::CompileShader(s);
  GLint ok = 0;
  gl::GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl::GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl::DeleteShader(s);
    throw Error(std::string("sphere shader does not compile: ") + log);
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint p = gl::CreateProgram();
  gl::AttachShader(p, vs);
  gl::AttachShader(p, fs);
  gl::LinkProgram(p);
  gl::DeleteShader(vs);
  gl::DeleteShader(fs);
  GLint ok = 0;
  gl::GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl::GetProgramInfoLog(p, sizeof log, nullptr, log);
    gl::DeleteProgram(p);
    throw Error(std::string("sphere program does not link: ") + log);
  }
  return p;
}

}  // namespace

SpherePipeline::SpherePipeline() {
  program_ = link(shaders::kSphereVertex, shaders::kSphereFragment);
  loc_view_ = gl::GetUniformLocation(program_, "u_view");
  loc_projection_ = gl::GetUniformLocation(program_, "u_projection");
  loc_orthographic_ = gl::GetUniformLocation(program_, "u_orthographic");
  loc_light_ = gl::GetUniformLocation(program_, "u_light");
  loc_cue_ = gl::GetUniformLocation(program_, "u_cue");
  gl::CreateBuffers(1, &vbo_);
  gl::CreateVertexArrays(1, &vao_);
  // One binding, advanced once per instance: vec4 sphere + normalised RGBA8 colour.
  gl::VertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(Sphere));
  gl::VertexArrayBindingDivisor(vao_, 0, 1);
  gl::EnableVertexArrayAttrib(vao_, 0);
  gl::VertexArrayAttribFormat(vao_, 0, 4, GL_FLOAT, GL_FALSE, 0);
  gl::VertexArrayAttribBinding(vao_, 0, 0);
  gl::EnableVertexArrayAttrib(vao_, 1);
  gl::VertexArrayAttribFormat(vao_, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Sphere, rgba));
  gl::VertexArrayAttribBinding(vao_, 1, 0);
  gl::check_gl("setting up the sphere pipeline");
}

SpherePipeline::~SpherePipeline() {
  release_target();
  gl::DeleteVertexArrays(1, &vao_);
  gl::DeleteBuffers(1, &vbo_);
  gl::DeleteProgram(program_);
}

void SpherePipeline::release_target() {
  if (!fbo_) return;
  gl::DeleteFramebuffers(1, &fbo_);
  gl::DeleteRenderbuffers(1, &colour_rb_);
  gl::DeleteRenderbuffers(1, &depth_rb_);
  fbo_ = colour_rb_ = depth_rb_ = 0;
}

void SpherePipeline::resize(int width, int height) {
  if (fbo_ && width == width_ && height == height_) return;
  release_target();
  gl::CreateRenderbuffers(1, &colour_rb_);
  gl::NamedRenderbufferStorage(colour_rb_, GL_RGBA8, width, height);
  gl::CreateRenderbuffers(1, &depth_rb_);
  gl::NamedRenderbufferStorage(depth_rb_, GL_DEPTH_COMPONENT32F, width, height);
  gl::CreateFramebuffers(1, &fbo_);
  gl::NamedFramebufferRenderbuffer(fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb_);
  gl::NamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  if (gl::CheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " offscreen framebuffer");
  width_ = width;
  height_ = height;
  pixels_.resize(std::size_t(width) * height * 4);
}

const std::vector<std::uint8_t>& SpherePipeline::draw(const std::vector<Sphere>& spheres, const Camera& camera,
                                                      int width, int height, Rect viewport, Rgb8 background) {
  resize(width, height);
  gl::BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl::Viewport(0, 0, width, height);
  gl::ClearColor(background.r / 255.f, background.g / 255.f, background.b / 255.f, 1.f);
  gl::ClearDepth(1.0);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl::Viewport(viewport.x, height - viewport.y - viewport.h, viewport.w, viewport.h);
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::UseProgram(program_);
  gl::ProgramUniformMatrix4fv(program_, loc_view_, 1, GL_FALSE, camera.view.data());
  gl::ProgramUniformMatrix4fv(program_, loc_projection_, 1, GL_FALSE, camera.projection.data());
  gl::ProgramUniform1i(program_, loc_orthographic_, camera.orthographic ? 1 : 0);
  gl::ProgramUniform3f(program_, loc_light_, -0.36f, 0.56f, 0.75f);  // upper left, in front (unit length)
  gl::ProgramUniform2f(program_, loc_cue_, camera.cue_near, camera.cue_far);
  if (!spheres.empty()) {
    gl::NamedBufferData(vbo_, GLsizeiptr(spheres.size() * sizeof(Sphere)), spheres.data(), GL_STREAM_DRAW);
    gl::BindVertexArray(vao_);
    gl::DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(spheres.size()));
  }
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
  gl::check_gl("drawing the spheres");
  return pixels_;
}

}  // namespace capsim::render
