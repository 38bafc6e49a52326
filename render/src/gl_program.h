#pragma once
/// \file gl_program.h
/// A linked GLSL program and the uniforms the renderer sets on it.

#include <epoxy/gl.h>

#include <string>

#include "drape/math.h"
#include "drape_render/camera.h"

namespace drape_render {

/// Owns one GL program object.
class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  /// Compiles and links the two stages; returns "" or "<name>: <compiler log>".
  std::string build(const char* name, const char* vertexSource, const char* fragmentSource);
  /// Makes it the current program.
  void use() const { glUseProgram(id_); }
  /// Location of a uniform (-1 when the compiler removed it, which GL ignores on set).
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

  void set(const char* name, int value) const { glUniform1i(uniform(name), value); }              ///< int / sampler
  void set(const char* name, float value) const { glUniform1f(uniform(name), value); }            ///< float
  void set(const char* name, drape::Vec3 v) const { glUniform3f(uniform(name), v.x, v.y, v.z); }  ///< vec3
  void set(const char* name, const Mat4& m) const { glUniformMatrix4fv(uniform(name), 1, GL_FALSE, m.m); }  ///< mat4

 private:
  GLuint id_ = 0;
};

}  // namespace drape_render
