// The demo scene on Mesa (MesaRender.h): the scene's state turned into GL
// calls one for one, so that the two pictures differ only where the two
// implementations do.
#include "MesaRender.h"

#include <GLES3/gl3.h>

#include <cstdlib>
#include <map>

#include "MesaGles.h"

namespace demo {

namespace {

struct GlProgram {
  GLuint id = 0;
  std::map<std::string, GLenum> types;  // active uniforms, arrays by their bare name
};

GLenum glEnum(raster::CompareFunc f) { return GL_NEVER + GLenum(f); }

GLenum glEnum(raster::BlendFactor f) {
  static const GLenum kFactors[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                                    GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                    GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
                                    GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};
  return kFactors[int(f)];
}

GLenum glEnum(raster::BlendEquation e) {
  return e == raster::BlendEquation::Add ? GL_FUNC_ADD : e == raster::BlendEquation::Subtract ? GL_FUNC_SUBTRACT : GL_FUNC_REVERSE_SUBTRACT;
}

GLenum glEnum(raster::Primitive p) {
  static const GLenum kModes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN};
  return kModes[int(p)];
}

void setUniform(const GlProgram& p, const Uniform& u) {
  std::string bare = u.name;
  if (bare.size() > 3 && bare.compare(bare.size() - 3, 3, "[0]") == 0) bare.resize(bare.size() - 3);
  const auto type = p.types.find(bare);
  if (type != p.types.end()) setUniformNumbers(glGetUniformLocation(p.id, u.name.c_str()), type->second, u.values);
}

}  // namespace

// Vertex data in buffer objects, as an application keeps it, so that a
// frame's time is not spent copying client arrays.
struct MesaScene::Objects {
  std::vector<GlProgram> programs;
  std::vector<GLuint> textures;
  std::vector<std::vector<GLuint>> attributeBuffers;  // a draw's, one an attribute
  std::vector<GLuint> indexBuffers;                   // a draw's, 0 without indices
};

MesaScene::MesaScene(const Scene& scene) : scene_(scene), gl_(std::make_unique<Objects>()) {}

MesaScene::~MesaScene() = default;

std::unique_ptr<MesaScene> MesaScene::open(const Scene& scene, std::string& error) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  if (!makeSurfacelessGlesContext(error)) return nullptr;
  std::unique_ptr<MesaScene> mesa(new MesaScene(scene));
  mesa->renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  GLuint framebuffer, color, depth;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, scene.width, scene.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, scene.width, scene.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "incomplete framebuffer";
    return nullptr;
  }

  for (const Program& p : scene.programs) {
    GlProgram& gp = mesa->gl_->programs.emplace_back();
    gp.id = glCreateProgram();
    glAttachShader(gp.id, compileShader(GL_VERTEX_SHADER, p.vertex, p.vertexFile, error));
    glAttachShader(gp.id, compileShader(GL_FRAGMENT_SHADER, p.fragment, p.fragmentFile, error));
    if (!error.empty()) return nullptr;
    glLinkProgram(gp.id);
    GLint ok = 0;
    glGetProgramiv(gp.id, GL_LINK_STATUS, &ok);
    if (!ok) {
      error = p.vertexFile + " with " + p.fragmentFile + " does not link";
      return nullptr;
    }
    gp.types = activeUniformTypes(gp.id);
  }
  for (const Texture& t : scene.textures) {
    GLuint id;
    glGenTextures(1, &id);
    const GLenum target = t.cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    glBindTexture(target, id);
    for (size_t f = 0; f < t.faces.size(); ++f)
      glTexImage2D(t.cube ? GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f) : GL_TEXTURE_2D, 0, GL_RGBA, t.size, t.size, 0,
                   GL_RGBA, GL_UNSIGNED_BYTE, t.faces[f].data());
    if (t.mipmap) glGenerateMipmap(target);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, t.minFilter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, t.magFilter);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, t.wrap);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, t.wrap);
    mesa->gl_->textures.push_back(id);
  }
  for (const Draw& d : scene.draws) {
    std::vector<GLuint>& buffers = mesa->gl_->attributeBuffers.emplace_back(d.attributes.size());
    glGenBuffers(GLsizei(buffers.size()), buffers.data());
    for (size_t a = 0; a < buffers.size(); ++a) {
      glBindBuffer(GL_ARRAY_BUFFER, buffers[a]);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(d.attributes[a].data.size() * 4), d.attributes[a].data.data(), GL_STATIC_DRAW);
    }
    GLuint indices = 0;
    if (!d.indices.empty()) {
      glGenBuffers(1, &indices);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(d.indices.size() * 2), d.indices.data(), GL_STATIC_DRAW);
    }
    mesa->gl_->indexBuffers.push_back(indices);
  }
  return mesa;
}

void MesaScene::draw() {
  const Scene& scene = scene_;
  glViewport(0, 0, scene.width, scene.height);
  glClearColor(scene.clear[0], scene.clear[1], scene.clear[2], scene.clear[3]);
  glClearDepthf(1.0f);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  for (size_t i = 0; i < scene.draws.size(); ++i) {
    const Draw& d = scene.draws[i];
    const GlProgram& p = gl_->programs[d.program];
    glUseProgram(p.id);
    for (const Uniform& u : d.uniforms) setUniform(p, u);
    for (GLuint unit = 0; unit < d.samplers.size(); ++unit) {
      const Texture& t = scene.textures[d.samplers[unit].second];
      glActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(t.cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, gl_->textures[d.samplers[unit].second]);
      glUniform1i(glGetUniformLocation(p.id, d.samplers[unit].first.c_str()), GLint(unit));
    }
    std::vector<GLint> enabled;
    for (size_t a = 0; a < d.attributes.size(); ++a) {
      const GLint location = glGetAttribLocation(p.id, d.attributes[a].name.c_str());
      if (location < 0) continue;
      glBindBuffer(GL_ARRAY_BUFFER, gl_->attributeBuffers[i][a]);
      glVertexAttribPointer(GLuint(location), d.attributes[a].size, GL_FLOAT, GL_FALSE, 0, nullptr);
      glEnableVertexAttribArray(GLuint(location));
      enabled.push_back(location);
    }
    const raster::RenderState& s = d.state;
    s.depthTest ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
    glDepthFunc(glEnum(s.depthFunc));
    glDepthMask(s.depthWrite ? GL_TRUE : GL_FALSE);
    glDepthRangef(s.depthNear, s.depthFar);
    s.cull ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
    glCullFace(s.cullFace == raster::CullFace::Front ? GL_FRONT : s.cullFace == raster::CullFace::Back ? GL_BACK : GL_FRONT_AND_BACK);
    glFrontFace(s.frontFaceCounterClockwise ? GL_CCW : GL_CW);
    s.blend ? glEnable(GL_BLEND) : glDisable(GL_BLEND);
    glBlendEquationSeparate(glEnum(s.blendRgb), glEnum(s.blendAlpha));
    glBlendFuncSeparate(glEnum(s.srcRgb), glEnum(s.dstRgb), glEnum(s.srcAlpha), glEnum(s.dstAlpha));
    glBlendColor(s.blendColor[0], s.blendColor[1], s.blendColor[2], s.blendColor[3]);
    glColorMask(s.colorMask[0], s.colorMask[1], s.colorMask[2], s.colorMask[3]);
    s.polygonOffsetFill ? glEnable(GL_POLYGON_OFFSET_FILL) : glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(s.polygonOffsetFactor, s.polygonOffsetUnits);
    if (d.indices.empty()) {
      glDrawArrays(glEnum(d.mode), 0, GLsizei(d.count));
    } else {
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl_->indexBuffers[i]);
      glDrawElements(glEnum(d.mode), GLsizei(d.count), GL_UNSIGNED_SHORT, nullptr);
    }
    for (GLint location : enabled) glDisableVertexAttribArray(GLuint(location));
  }
  glFinish();
}

bool MesaScene::pixels(std::vector<uint8_t>& rgba, std::string& error) const {
  rgba.assign(size_t(scene_.width) * size_t(scene_.height) * 4, 0);
  glReadPixels(0, 0, scene_.width, scene_.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    error = "GL error " + std::to_string(e);
    return false;
  }
  return true;
}

}  // namespace demo
