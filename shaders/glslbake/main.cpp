// glslbake: compiles one GLSL program (vertex + fragment) to SPIR-V and its reflection.
//   glslbake --name NAME --vert FILE --frag FILE --out-dir DIR
// writes DIR/NAME.vert.spv, DIR/NAME.frag.spv and DIR/NAME.reflect, each atomically. The baker
// is resgen bake's (engine/bake), the option table and its parser every program's
// (core/command_line.hpp).
// Exit status: 0 success, 1 compile or I/O error (messages "file:line: message" on stderr),
// 2 usage error.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "bake/baked_program.hpp"
#include "core/command_line.hpp"
#include "files/error.hpp"
#include "files/output.hpp"

namespace {

using crystals::OptionRow;
using crystals::UsageError;

struct Arguments {
    std::optional<std::string> name, vert, frag, outDir;
};

// Each option once (a name is then judged by the name rule, as resgen bake's is).
void storeOnce(std::optional<std::string>& field, std::string_view value,
               const std::string& option) {
    if (field) throw UsageError(option + " given twice");
    field = value;
}

// A file or a folder: once, and not empty.
void storePath(std::optional<std::string>& field, std::string_view value,
               const std::string& option) {
    storeOnce(field, value, option);
    if (value.empty()) throw UsageError(option + " needs a non-empty value");
}

const OptionRow<Arguments> kOptions[] = {
    {"name", 0, "NAME",
     "The program's name: letters, digits, '_', '-' or '.' (resgen bake's rule).",
     [](Arguments& a, std::string_view v, const std::string& n) { storeOnce(a.name, v, n); }},
    {"vert", 0, "FILE", "The vertex shader's source.",
     [](Arguments& a, std::string_view v, const std::string& n) { storePath(a.vert, v, n); }},
    {"frag", 0, "FILE", "The fragment shader's source.",
     [](Arguments& a, std::string_view v, const std::string& n) { storePath(a.frag, v, n); }},
    {"out-dir", 0, "DIR", "The folder the three files go in (created if missing).",
     [](Arguments& a, std::string_view v, const std::string& n) { storePath(a.outDir, v, n); }},
    {"help", 'h', nullptr, "Print this help and exit.",
     [](Arguments&, std::string_view, const std::string&) {}},  // helpAsked answers it first
};

std::string usageText() {
    return "usage: glslbake --name NAME --vert FILE --frag FILE --out-dir DIR\n"
           "\n"
           "Compiles an OpenGL 3.3 core vertex + fragment shader pair to Vulkan 1.1 SPIR-V and "
           "writes\n"
           "  DIR/NAME.vert.spv  DIR/NAME.frag.spv  DIR/NAME.reflect (crystals-reflection 2 text)\n"
           "Exit status: 0 on success, 1 on a compile or I/O error, 2 on a usage error.\n"
           "\nOptions:\n" +
           crystals::optionHelp(kOptions);
}

struct IoError {
    std::string message;
};

// Through files::Output (the programs' one policy, docs/architecture.md#file-outputs): a
// temporary file renamed over PATH, so readers never see a partial file.
void writeAtomically(const std::filesystem::path& path, const std::vector<std::byte>& bytes) {
    try {
        files::Output out(path);
        out.write(bytes);
        out.commit();
    } catch (const files::Error& e) {
        throw IoError{e.what()};
    }
}

Arguments parse(std::span<const std::string_view> args) {
    Arguments a;
    crystals::parseOptions(kOptions, args, a);
    if (!a.name || !a.vert || !a.frag || !a.outDir)
        throw UsageError("--name, --vert, --frag and --out-dir are all required");
    if (const std::string problem = bake::nameProblem(*a.name); !problem.empty())
        throw UsageError("--name: " + problem);
    return a;
}

int bakeInto(const Arguments& a) {
    const bake::BakedProgram baked = bake::bakeProgram(
        *a.name, {*a.vert, bake::readSource(*a.vert)}, {*a.frag, bake::readSource(*a.frag)});
    for (const std::string& w : baked.program.warnings) std::cerr << w << "\n";
    const std::filesystem::path dir(*a.outDir);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw IoError{*a.outDir + ": cannot create directory: " + ec.message()};
    for (const bake::BakedFile& file : baked.files) writeAtomically(dir / file.name, file.bytes);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string_view> args(argv + (argc > 0 ? 1 : 0), argv + argc);
    if (crystals::helpAsked(args)) {
        std::cout << usageText();
        return 0;
    }
    Arguments arguments;
    try {
        arguments = parse(args);
    } catch (const UsageError& e) {
        std::cerr << "glslbake: " << e.what() << "\n" << usageText();
        return 2;
    }
    try {
        return bakeInto(arguments);
    } catch (const glsl::CompileError& e) {
        std::cerr << e.what() << "\n";
    } catch (const IoError& e) {
        std::cerr << "glslbake: " << e.message << "\n";
    } catch (const std::exception& e) {
        std::cerr << "glslbake: " << e.what() << "\n";
    }
    return 1;
}
