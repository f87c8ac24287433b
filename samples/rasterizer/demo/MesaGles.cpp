#include "MesaGles.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace demo {

bool makeSurfacelessGlesContext(std::string& error) {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) {
    error = "no eglGetPlatformDisplayEXT";
    return false;
  }
  EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    error = "no surfaceless EGL display";
    return false;
  }
  // The surfaceless platform offers pbuffer configs only (EGL_SURFACE_TYPE defaults to windows).
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_NONE};
  EGLConfig config;
  EGLint configs = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs == 0) {
    error = "no OpenGL ES 3 config";
    return false;
  }
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    error = "no surfaceless OpenGL ES 3 context";
    return false;
  }
  return true;
}

GLuint compileShader(GLenum stage, const std::string& source, const std::string& what, std::string& error) {
  const GLuint s = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = what + ": " + log;
  }
  return s;
}

std::map<std::string, GLenum> activeUniformTypes(GLuint program) {
  std::map<std::string, GLenum> types;
  GLint count = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  for (GLint u = 0; u < count; ++u) {
    char name[256];
    GLint size;
    GLenum type;
    glGetActiveUniform(program, GLuint(u), sizeof name, nullptr, &size, &type, name);
    std::string bare = name;
    if (bare.size() > 3 && bare.compare(bare.size() - 3, 3, "[0]") == 0) bare.resize(bare.size() - 3);
    types[bare] = type;
  }
  return types;
}

bool setUniformNumbers(GLint location, GLenum type, const std::vector<double>& values) {
  const std::vector<float> f(values.begin(), values.end());
  const std::vector<GLint> i(values.begin(), values.end());
  const GLsizei n = GLsizei(values.size());
  switch (type) {
    case GL_FLOAT: glUniform1fv(location, n, f.data()); return true;
    case GL_FLOAT_VEC2: glUniform2fv(location, n / 2, f.data()); return true;
    case GL_FLOAT_VEC3: glUniform3fv(location, n / 3, f.data()); return true;
    case GL_FLOAT_VEC4: glUniform4fv(location, n / 4, f.data()); return true;
    case GL_FLOAT_MAT3: glUniformMatrix3fv(location, n / 9, GL_FALSE, f.data()); return true;
    case GL_FLOAT_MAT4: glUniformMatrix4fv(location, n / 16, GL_FALSE, f.data()); return true;
    case GL_INT: case GL_BOOL: case GL_SAMPLER_2D: case GL_SAMPLER_CUBE: glUniform1iv(location, n, i.data()); return true;
    default: return false;
  }
}

}  // namespace demo
