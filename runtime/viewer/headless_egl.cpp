#include "ringside/viewer/headless.hpp"

#include <algorithm>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

namespace ringside::viewer {

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) return Error::usage("headless: the size must be 16..8192 pixels");
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) return Error::io("EGL", "no eglGetPlatformDisplayEXT: Mesa's EGL (libegl-mesa0) is needed for headless rendering");
  EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor))
    return Error::io("EGL", "cannot open Mesa's surfaceless EGL display (install libegl-mesa0 and libgl1-mesa-dri)");
  if (!eglBindAPI(EGL_OPENGL_API)) return Error::io("EGL", "OpenGL is not available through EGL");
  const EGLint attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attrs);
  if (c == EGL_NO_CONTEXT || !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c))
    return Error::io("EGL", "cannot create a current OpenGL 3.3 core context without a surface");
  std::unique_ptr<HeadlessContext> h(new HeadlessContext);
  h->width_ = width, h->height_ = height, h->display_ = d, h->context_ = c;
  glGenFramebuffers(1, &h->fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, h->fbo_);
  glGenRenderbuffers(1, &h->colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, h->colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, h->colour_);
  glGenRenderbuffers(1, &h->depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, h->depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, h->depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) return Error::io("EGL", "the offscreen framebuffer is incomplete");
  return h;
}

HeadlessContext::~HeadlessContext() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (colour_) glDeleteRenderbuffers(1, &colour_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
}

void HeadlessContext::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> HeadlessContext::read_rgba() const {
  std::vector<std::uint8_t> px(static_cast<size_t>(width_) * height_ * 4), flipped(px.size());
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const size_t row = static_cast<size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y) std::copy_n(px.data() + (height_ - 1 - y) * row, row, flipped.data() + y * row);
  return flipped;
}

std::vector<float> HeadlessContext::read_depth(float n, float f) const {
  std::vector<float> d(static_cast<size_t>(width_) * height_), out(d.size());
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const float z = d[static_cast<size_t>(height_ - 1 - y) * width_ + x];
      const float ndc = 2 * z - 1;  // back to eye distance from the standard perspective depth
      out[static_cast<size_t>(y) * width_ + x] = z >= 1.0f ? f : 2 * n * f / (f + n - ndc * (f - n));
    }
  return out;
}

}  // namespace ringside::viewer
