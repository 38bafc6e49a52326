/// \file gl_program.cpp
/// Shader compilation with the driver's log in the error.

#include "gl_program.h"

namespace drape_render {
namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log;
}

/// Returns "" or the log; *shader is the compiled stage either way (0 if it could not be created).
std::string compileStage(GLenum stage, const char* source, GLuint* shader) {
  *shader = glCreateShader(stage);
  glShaderSource(*shader, 1, &source, nullptr);
  glCompileShader(*shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
  return ok == GL_TRUE ? std::string() : shaderLog(*shader);
}

}  // namespace

GlProgram::~GlProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

std::string GlProgram::build(const char* name, const char* vertexSource, const char* fragmentSource) {
  GLuint vertex = 0, fragment = 0;
  std::string error = compileStage(GL_VERTEX_SHADER, vertexSource, &vertex);
  if (error.empty()) error = compileStage(GL_FRAGMENT_SHADER, fragmentSource, &fragment);
  if (error.empty()) {
    id_ = glCreateProgram();
    glAttachShader(id_, vertex);
    glAttachShader(id_, fragment);
    glLinkProgram(id_);
    GLint ok = GL_FALSE;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      GLint length = 0;
      glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
      error.assign(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
      if (length > 0) glGetProgramInfoLog(id_, length, nullptr, error.data());
    }
  }
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  return error.empty() ? error : std::string(name) + ": " + error;
}

}  // namespace drape_render
