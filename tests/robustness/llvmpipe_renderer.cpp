#include "llvmpipe_renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES2/gl2.h>

#include <cstdlib>
#include <cstring>

namespace kit_test {

namespace {

const char* vertex_shader = R"(
attribute vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
)";
const char* fragment_shader = R"(
precision mediump float;
uniform vec4 colour;
void main() { gl_FragColor = colour; }
)";

bool compile(GLuint shader, const char* source, std::string& why_not) {
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) why_not = "a shader did not compile";
  return ok;
}

// Mesa's surfaceless platform, software rendering forced; EGL_NO_DISPLAY with the reason when
// there is none.
EGLDisplay surfaceless_display(std::string& why_not) {
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_extensions || !std::strstr(client_extensions, "EGL_MESA_platform_surfaceless")) {
    why_not = "EGL has no EGL_MESA_platform_surfaceless (Debian: libegl-mesa0)";
    return EGL_NO_DISPLAY;
  }
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) {
    why_not = "EGL has no eglGetPlatformDisplayEXT";
    return EGL_NO_DISPLAY;
  }
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    why_not = "eglInitialize failed on the surfaceless platform (Debian: libegl-mesa0, libgl1-mesa-dri)";
    return EGL_NO_DISPLAY;
  }
  return display;
}

// An OpenGL ES 2 context without a surface, made current; EGL_NO_CONTEXT with the reason when
// there is none.
EGLContext current_context(EGLDisplay display, std::string& why_not) {
  const EGLint context_attributes[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
  EGLContext context = EGL_NO_CONTEXT;
  if (eglBindAPI(EGL_OPENGL_ES_API))
    context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    why_not = "no OpenGL ES 2 context without a surface (EGL_KHR_no_config_context, EGL_KHR_surfaceless_context)";
    return EGL_NO_CONTEXT;
  }
  return context;
}

// A framebuffer object of the given size, bound: an RGBA texture and a depth buffer.
bool make_framebuffer(int fb_width, int fb_height, GLuint& texture, GLuint& framebuffer, GLuint& depth_buffer,
                      std::string& why_not) {
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, fb_width, fb_height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  // 16-bit depth, the one depth format OpenGL ES 2 guarantees; enabled only by time_draw's depth test.
  glGenRenderbuffers(1, &depth_buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT16, fb_width, fb_height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    why_not = "the framebuffer object is incomplete";
    return false;
  }
  return true;
}

// The shader program (position in, one colour out), linked and in use; false with the reason.
bool use_program(GLuint& program, std::string& why_not) {
  const GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
  if (!compile(vs, vertex_shader, why_not) || !compile(fs, fragment_shader, why_not)) return false;
  program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glBindAttribLocation(program, 0, "position");
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    why_not = "the shader program did not link";
    return false;
  }
  glUseProgram(program);
  return true;
}

}  // namespace

std::unique_ptr<llvmpipe_renderer> llvmpipe_renderer::open(int width, int height, int margin, std::string& why_not) {
  EGLDisplay display = surfaceless_display(why_not);
  if (display == EGL_NO_DISPLAY) return nullptr;
  std::unique_ptr<llvmpipe_renderer> r(new llvmpipe_renderer);
  r->display = display;
  r->width = width;
  r->height = height;
  r->margin = margin;
  const int fb_width = width + 2 * margin, fb_height = height + 2 * margin;
  r->context = current_context(display, why_not);
  if (r->context == EGL_NO_CONTEXT) return nullptr;
  const char* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  r->renderer = name ? name : "";
  if (r->renderer.find("llvmpipe") == std::string::npos) {
    why_not = "the renderer is '" + r->renderer + "', not llvmpipe";
    return nullptr;
  }
  if (!make_framebuffer(fb_width, fb_height, r->texture, r->framebuffer, r->depth_buffer, why_not)) return nullptr;
  if (!use_program(r->program, why_not)) return nullptr;
  r->colour_location = glGetUniformLocation(r->program, "colour");
  glGenBuffers(1, &r->vertex_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, r->vertex_buffer);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glViewport(0, 0, fb_width, fb_height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  if (glGetError() != GL_NO_ERROR) {
    why_not = "a GL error while setting up";
    return nullptr;
  }
  return r;
}

llvmpipe_renderer::~llvmpipe_renderer() {
  if (!display) return;
  if (context) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
  }
  eglTerminate(display);
}

void llvmpipe_renderer::upload(const std::vector<screen_triangle>& triangles, const std::vector<vertex_depths>* depths) {
  // Window point (margin + x, margin + height - y), in normalised device coordinates; depth d in
  // [0, 1] is NDC z = 2d - 1.
  const double fb_width = width + 2 * margin, fb_height = height + 2 * margin;
  std::vector<float> xyz;
  xyz.reserve(triangles.size() * 9);
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d& p = triangles[i][k];
      xyz.push_back(float(2.0 * (margin + p.x()) / fb_width - 1.0));
      xyz.push_back(float(2.0 * (margin + height - p.y()) / fb_height - 1.0));
      xyz.push_back(depths ? 2.0f * (*depths)[i][k] - 1.0f : 0.0f);
    }
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(xyz.size() * sizeof(float)), xyz.data(), GL_STATIC_DRAW);
  vertex_count = int(triangles.size() * 3);
}

std::vector<int> llvmpipe_renderer::count_coverage(const std::vector<screen_triangle>& triangles) {
  upload(triangles);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glUniform4f(colour_location, 1.0f / 255.0f, 0, 0, 0);
  glDrawArrays(GL_TRIANGLES, 0, vertex_count);
  std::vector<unsigned char> rgba(size_t(width) * height * 4);
  glReadPixels(margin, margin, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  std::vector<int> count(size_t(width) * height);
  // Row r read holds the window y in [margin + r, margin + r + 1), which is the kit's row
  // height - 1 - r.
  for (int r = 0; r < height; ++r)
    for (int x = 0; x < width; ++x) count[size_t(height - 1 - r) * width + x] = rgba[(size_t(r) * width + x) * 4];
  return count;
}

bench_time llvmpipe_renderer::time_draw(const std::vector<screen_triangle>& triangles, int runs,
                                        const std::vector<vertex_depths>* depths) {
  upload(triangles, depths);
  glDisable(GL_BLEND);
  if (depths) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepthf(1.0f);
  }
  glUniform4f(colour_location, 1.0f, 0.5f, 0.25f, 1.0f);
  std::vector<bench_time> times;
  for (int i = 0; i <= runs; ++i) {
    glClear(depths ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT);
    glFinish();
    const bench_stopwatch watch;
    glDrawArrays(GL_TRIANGLES, 0, vertex_count);
    glFinish();
    if (i > 0) times.push_back(watch.elapsed());  // run 0 warms up (the shader variant is compiled then)
  }
  glDisable(GL_DEPTH_TEST);
  return median(times);
}

}  // namespace kit_test
