// gl_program.hpp — a linked GLSL program built from embedded shader files, with uniform setters
// by name. Compile and link failures throw viper::Error naming the program, the file and the
// driver's log.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "viewer/detail/gl.hpp"

namespace viper::viewer::detail {

struct ShaderStage {
    GLenum type;       // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
    std::string path;  // embedded shader file
};

class Program {
  public:
    Program(std::string name, const std::vector<ShaderStage>& stages,
            const std::string& defines = {});
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    void use() const { glUseProgram(id_); }
    GLuint id() const { return id_; }

    // Setters for the program in use; names the program does not have (or optimised away)
    // are ignored, so shared uniform blocks can be set on every program.
    void set(const char* name, int value);
    void set(const char* name, float value);
    void set(const char* name, const glm::vec2& value);
    void set(const char* name, const glm::vec3& value);
    void set(const char* name, const glm::ivec3& value);
    void set(const char* name, const glm::mat4& value);
    void set(const char* name, const glm::vec3* values, int count);
    void set(const char* name, const glm::mat4* values, int count);

  private:
    GLint location(const char* name);

    std::string name_;
    GLuint id_ = 0;
    std::unordered_map<std::string, GLint> locations_;
};

}  // namespace viper::viewer::detail
