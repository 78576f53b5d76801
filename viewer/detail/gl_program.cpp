#include "viewer/detail/gl_program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "libcompute/runtime/error.hpp"
#include "viewer/shader_sources.hpp"

namespace viper::viewer::detail {

namespace {

std::string info_log(GLuint object, bool program) {
    GLint length = 0;
    if (program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    if (program)
        glGetProgramInfoLog(object, length, nullptr, log.data());
    else
        glGetShaderInfoLog(object, length, nullptr, log.data());
    return log.c_str();
}

}  // namespace

Program::Program(std::string name, const std::vector<ShaderStage>& stages,
                 const std::string& defines)
    : name_(std::move(name)) {
    std::vector<GLuint> shaders;
    const auto cleanup = [&] {
        for (GLuint shader : shaders)
            glDeleteShader(shader);
    };
    for (const auto& stage : stages) {
        const std::string text = assemble_shader(stage.path, defines);
        const GLuint shader = glCreateShader(stage.type);
        shaders.push_back(shader);
        const char* pointer = text.c_str();
        glShaderSource(shader, 1, &pointer, nullptr);
        glCompileShader(shader);
        GLint ok = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            const auto log = info_log(shader, false);
            cleanup();
            throw Error("shader '" + stage.path + "' of program '" + name_ +
                        "' does not compile:\n" + log);
        }
    }
    id_ = glCreateProgram();
    for (GLuint shader : shaders)
        glAttachShader(id_, shader);
    glLinkProgram(id_);
    cleanup();
    GLint ok = 0;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        const auto log = info_log(id_, true);
        glDeleteProgram(id_);
        throw Error("program '" + name_ + "' does not link:\n" + log);
    }
}

Program::~Program() {
    glDeleteProgram(id_);
}

GLint Program::location(const char* name) {
    auto found = locations_.find(name);
    if (found == locations_.end())
        found = locations_.emplace(name, glGetUniformLocation(id_, name)).first;
    return found->second;
}

void Program::set(const char* name, int value) {
    glUniform1i(location(name), value);
}
void Program::set(const char* name, float value) {
    glUniform1f(location(name), value);
}
void Program::set(const char* name, const glm::vec2& value) {
    glUniform2fv(location(name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec3& value) {
    glUniform3fv(location(name), 1, glm::value_ptr(value));
}

void Program::set(const char* name, const glm::ivec3& value) {
    glUniform3i(location(name), value.x, value.y, value.z);
}
void Program::set(const char* name, const glm::mat4& value) {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec3* values, int count) {
    glUniform3fv(location(name), count, glm::value_ptr(values[0]));
}
void Program::set(const char* name, const glm::mat4* values, int count) {
    glUniformMatrix4fv(location(name), count, GL_FALSE, glm::value_ptr(values[0]));
}

}  // namespace viper::viewer::detail
