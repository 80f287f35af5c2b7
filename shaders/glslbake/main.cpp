// glslbake: compiles one GLSL program (vertex + fragment) to SPIR-V and its reflection.
//   glslbake --name NAME --vert FILE --frag FILE --out-dir DIR
// writes DIR/NAME.vert.spv, DIR/NAME.frag.spv and DIR/NAME.reflect, each atomically.
// Exit status: 0 success, 1 compile or I/O error (messages "file:line: message" on stderr),
// 2 usage error.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "files/error.hpp"
#include "files/output.hpp"
#include "glsl/program.hpp"

namespace {

constexpr std::string_view kUsage =
    "usage: glslbake --name NAME --vert FILE --frag FILE --out-dir DIR\n"
    "\n"
    "Compiles an OpenGL 3.3 core vertex + fragment shader pair to Vulkan 1.1 SPIR-V and writes\n"
    "  DIR/NAME.vert.spv  DIR/NAME.frag.spv  DIR/NAME.reflect (crystals-reflection 2 text)\n"
    "Exit status: 0 on success, 1 on a compile or I/O error, 2 on a usage error.\n";

struct IoError {
    std::string message;
};

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError{path + ": cannot open for reading"};
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw IoError{path + ": read error"};
    return text;
}

// Through files::Output (the programs' one policy, docs/architecture.md#file-outputs): a
// temporary file renamed over PATH, so readers never see a partial file.
void writeAtomically(const std::filesystem::path& path, const void* data, size_t size) {
    try {
        files::Output out(path);
        out.write({static_cast<const std::byte*>(data), size});
        out.commit();
    } catch (const files::Error& e) {
        throw IoError{e.what()};
    }
}

void writeSpirv(const std::filesystem::path& path, const std::vector<uint32_t>& words) {
    writeAtomically(path, words.data(), words.size() * sizeof(uint32_t));
}

int usage(const std::string& message) {
    std::cerr << "glslbake: " << message << "\n" << kUsage;
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string name, vert, frag, outDir;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::cout << kUsage;
            return 0;
        }
        std::string* target = nullptr;
        if (arg == "--name") target = &name;
        if (arg == "--vert") target = &vert;
        if (arg == "--frag") target = &frag;
        if (arg == "--out-dir") target = &outDir;
        if (!target) return usage("unknown argument '" + std::string(arg) + "'");
        if (i + 1 >= argc) return usage(std::string(arg) + " needs a value");
        if (!target->empty()) return usage(std::string(arg) + " given twice");
        *target = argv[++i];
        if (target->empty()) return usage(std::string(arg) + " needs a non-empty value");
    }
    if (name.empty() || vert.empty() || frag.empty() || outDir.empty())
        return usage("--name, --vert, --frag and --out-dir are all required");
    if (name.find('/') != std::string::npos) return usage("--name must not contain '/'");

    try {
        const glsl::Source vs{vert, readFile(vert)};
        const glsl::Source fs{frag, readFile(frag)};
        const glsl::Program program = glsl::compileProgram(vs, fs);
        for (const std::string& w : program.warnings) std::cerr << w << "\n";

        const std::filesystem::path dir(outDir);
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw IoError{outDir + ": cannot create directory: " + ec.message()};
        writeSpirv(dir / (name + ".vert.spv"), program.vertexSpirv);
        writeSpirv(dir / (name + ".frag.spv"), program.fragmentSpirv);
        const std::string reflection = glsl::serializeReflection(program.reflection);
        writeAtomically(dir / (name + ".reflect"), reflection.data(), reflection.size());
    } catch (const glsl::CompileError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    } catch (const IoError& e) {
        std::cerr << "glslbake: " << e.message << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "glslbake: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
