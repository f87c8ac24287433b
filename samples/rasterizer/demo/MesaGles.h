// OpenGL ES on Mesa, the parts lanevm's two users of it share (this demo's
// Mesa renderer and the Mesa benchmark, bench/mesa): a context without a
// window, and uniforms set from numbers by their GL type.
#pragma once

#include <GLES3/gl3.h>

#include <map>
#include <string>
#include <vector>

namespace demo {

// An OpenGL ES 3 context through EGL's surfaceless platform, current on the
// calling thread; false with the reason when there is no such display or
// context.
bool makeSurfacelessGlesContext(std::string& error);

// A shader of `stage` from GLSL; on a compile error, `error` gets `what`,
// ": " and the log. The shader is returned either way, for the caller to
// attach or drop.
GLuint compileShader(GLenum stage, const std::string& source, const std::string& what, std::string& error);

// A linked program's active uniforms by GL name, an array by its bare name
// ("palette", not "palette[0]"), with their GL types.
std::map<std::string, GLenum> activeUniformTypes(GLuint program);

// glUniform* for a uniform of `type` at `location` from numbers (floats,
// ints, bools, samplers; vec2-4; mat3 and mat4, column-major); false for a
// type this does not set.
bool setUniformNumbers(GLint location, GLenum type, const std::vector<double>& values);

}  // namespace demo
