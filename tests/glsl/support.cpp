#include "support.hpp"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "support/process.hpp"

namespace shader_test {

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const std::filesystem::path& path, const void* data, size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

void writeText(const std::filesystem::path& path, const std::string& text) {
    writeBytes(path, text.data(), text.size());
}

std::vector<uint32_t> readSpirv(const std::filesystem::path& path) {
    const std::string bytes = readText(path);
    if (bytes.size() % 4 != 0) throw std::runtime_error(path.string() + ": not whole words");
    std::vector<uint32_t> words(bytes.size() / 4);
    std::copy(bytes.begin(), bytes.end(), reinterpret_cast<char*>(words.data()));
    return words;
}

glsl::Source builtinSource(const std::string& relative) {
    const std::filesystem::path file = std::filesystem::path(CRYSTALS_SHADER_SOURCE_DIR) / relative;
    return {"shaders/" + relative, readText(file)};
}

CommandResult run(const std::vector<std::string>& argv) {
    const TempDir io(TempDir::OnFailure::remove);
    CommandResult result;
    result.exitCode = crystals::test::run(argv, {.log = io / "output"});
    result.output = crystals::test::readFile(io / "output");
    return result;
}

std::string validateSpirv(const std::vector<uint32_t>& spirv) {
    const TempDir dir(TempDir::OnFailure::remove);
    const auto file = dir.path() / "module.spv";
    writeBytes(file, spirv.data(), spirv.size() * 4);
    const CommandResult r = run({SPIRV_VAL_EXECUTABLE, "--target-env", "vulkan1.1", file.string()});
    if (r.exitCode == 0) return {};
    return "spirv-val failed (" + std::to_string(r.exitCode) + "): " + r.output;
}

std::string disassemble(const std::vector<uint32_t>& spirv) {
    const TempDir dir(TempDir::OnFailure::remove);
    const auto file = dir.path() / "module.spv";
    writeBytes(file, spirv.data(), spirv.size() * 4);
    const CommandResult r = run({SPIRV_DIS_EXECUTABLE, "--raw-id", file.string()});
    if (r.exitCode != 0) throw std::runtime_error("spirv-dis failed: " + r.output);
    return r.output;
}

namespace {

std::vector<std::vector<std::string>> tokenLines(const std::string& text) {
    std::vector<std::vector<std::string>> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::vector<std::string> tokens;
        std::string w;
        while (words >> w) tokens.push_back(w);
        if (!tokens.empty()) lines.push_back(std::move(tokens));
    }
    return lines;
}

std::string unquote(const std::string& s) {
    return s.size() >= 2 && s.front() == '"' ? s.substr(1, s.size() - 2) : s;
}

}  // namespace

std::map<std::string, uint32_t> blockOffsets(const std::string& disassembly,
                                             const std::string& structName) {
    const auto lines = tokenLines(disassembly);
    std::string structId;
    for (const auto& t : lines)
        if (t.size() == 3 && t[0] == "OpName" && unquote(t[2]) == structName) structId = t[1];
    std::map<std::string, std::string> memberNames;  // index -> name
    for (const auto& t : lines)
        if (t.size() == 4 && t[0] == "OpMemberName" && t[1] == structId)
            memberNames[t[2]] = unquote(t[3]);
    std::map<std::string, uint32_t> offsets;
    for (const auto& t : lines)
        if (t.size() == 5 && t[0] == "OpMemberDecorate" && t[1] == structId && t[3] == "Offset")
            offsets[memberNames.at(t[2])] = static_cast<uint32_t>(std::stoul(t[4]));
    return offsets;
}

std::map<std::string, uint32_t> decorations(const std::string& disassembly,
                                            const std::string& decoration) {
    const auto lines = tokenLines(disassembly);
    std::map<std::string, std::string> names;  // id -> name
    for (const auto& t : lines)
        if (t.size() == 3 && t[0] == "OpName") names[t[1]] = unquote(t[2]);
    std::map<std::string, uint32_t> result;
    for (const auto& t : lines)
        if (t.size() == 4 && t[0] == "OpDecorate" && t[2] == decoration)
            result[names[t[1]]] = static_cast<uint32_t>(std::stoul(t[3]));
    return result;
}

}  // namespace shader_test
