#include "glsl/glslang_process.hpp"

#include <glslang/Public/ShaderLang.h>

namespace glsl::detail {
namespace {

std::mutex& glslangMutex() {
    static std::mutex m;
    return m;
}

struct GlslangProcess {
    GlslangProcess() { glslang::InitializeProcess(); }
    ~GlslangProcess() { glslang::FinalizeProcess(); }
    GlslangProcess(const GlslangProcess&) = delete;
    GlslangProcess& operator=(const GlslangProcess&) = delete;
};

}  // namespace

GlslangLock::GlslangLock() : lock_(glslangMutex()) {
    static GlslangProcess process;
}

}  // namespace glsl::detail
