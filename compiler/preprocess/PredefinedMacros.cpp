// Compiled without RTTI, as Debian builds glslang: the class below derives
// from one of glslang's, whose type information the library does not have.
#include <glslang/Include/InfoSink.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/MachineIndependent/parseVersions.h>

#include "compiler/frontend/GlslFrontEnd.h"

namespace lanevm::compiler {

namespace {

// glslang's version checks, only to ask for its preamble; they report nothing.
class VersionQuery : public glslang::TParseVersions {
 public:
  using TParseVersions::TParseVersions;
  void C_DECL error(const glslang::TSourceLoc&, const char*, const char*, const char*, ...) override {}
  void C_DECL warn(const glslang::TSourceLoc&, const char*, const char*, const char*, ...) override {}
  void C_DECL ppError(const glslang::TSourceLoc&, const char*, const char*, const char*, ...) override {}
  void C_DECL ppWarn(const glslang::TSourceLoc&, const char*, const char*, const char*, ...) override {}
};

}  // namespace

std::string predefinedMacros(const GlslVersion& version, Stage stage) {
  // glslang's reading of the profile: none given is core from GLSL 1.50 on.
  const EProfile profile = version.es                                 ? EEsProfile
                           : version.profile == "compatibility"       ? ECompatibilityProfile
                           : version.profile == "core" || version.number >= 150 ? ECoreProfile
                                                                       : ENoProfile;
  const EShLanguage language = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TIntermediate intermediate(language, version.number, profile);
  TInfoSink sink;
  const glslang::SpvVersion spirv;
  VersionQuery query(intermediate, version.number, profile, spirv, language, sink, false, EShMsgDefault);
  std::string preamble;
  query.getPreamble(preamble);
  return preamble;
}

}  // namespace lanevm::compiler
