// The "crystals-reflection 2" text format (see glsl/program.hpp); version 1 is read too.
#include <array>
#include <charconv>
#include <set>
#include <stdexcept>

#include "glsl/program.hpp"

namespace glsl {
namespace {

constexpr std::string_view kHeader = "crystals-reflection 2";
constexpr std::string_view kHeaderVersion1 = "crystals-reflection 1";
constexpr size_t kVersion1Types = 12;  // version 1 knew kTypeNames' first 12

constexpr std::array<std::pair<UniformType, std::string_view>, 25> kTypeNames{{
    {UniformType::Float, "float"},   {UniformType::Int, "int"},
    {UniformType::UInt, "uint"},     {UniformType::Bool, "bool"},
    {UniformType::Vec2, "vec2"},     {UniformType::Vec3, "vec3"},
    {UniformType::Vec4, "vec4"},     {UniformType::IVec2, "ivec2"},
    {UniformType::IVec3, "ivec3"},   {UniformType::IVec4, "ivec4"},
    {UniformType::Mat3, "mat3"},     {UniformType::Mat4, "mat4"},
    {UniformType::UVec2, "uvec2"},   {UniformType::UVec3, "uvec3"},
    {UniformType::UVec4, "uvec4"},   {UniformType::BVec2, "bvec2"},
    {UniformType::BVec3, "bvec3"},   {UniformType::BVec4, "bvec4"},
    {UniformType::Mat2, "mat2"},     {UniformType::Mat2x3, "mat2x3"},
    {UniformType::Mat2x4, "mat2x4"}, {UniformType::Mat3x2, "mat3x2"},
    {UniformType::Mat3x4, "mat3x4"}, {UniformType::Mat4x2, "mat4x2"},
    {UniformType::Mat4x3, "mat4x3"},
}};

bool isIdentStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// identifier ( "." identifier | "[" digits "]" )*
bool validName(std::string_view s) {
    size_t i = 0;
    auto ident = [&] {
        if (i >= s.size() || !isIdentStart(s[i])) return false;
        while (i < s.size() && (isIdentStart(s[i]) || isDigit(s[i]))) ++i;
        return true;
    };
    if (!ident()) return false;
    while (i < s.size()) {
        if (s[i] == '.') {
            ++i;
            if (!ident()) return false;
        } else if (s[i] == '[') {
            const size_t start = ++i;
            while (i < s.size() && isDigit(s[i])) ++i;
            if (i == start || i >= s.size() || s[i] != ']') return false;
            ++i;
        } else {
            return false;
        }
    }
    return true;
}

class Parser {
  public:
    Parser(std::string_view text, std::string_view label) : text_(text), label_(label) {}

    Reflection run() {
        Reflection r;
        if (!nextLine()) error("empty input, expected '" + std::string(kHeader) + "'");
        if (line_ == kHeaderVersion1)
            knownTypes_ = kVersion1Types;
        else if (line_ != kHeader)
            error("expected '" + std::string(kHeader) + "' (or version 1)");

        expectLine("block");
        split("block", 3);
        r.uniformBlockBinding = number(1, "binding");
        r.uniformBlockSize = number(2, "size");
        if (r.uniformBlockSize % 16 != 0) error("field 'size': not a multiple of 16");

        std::set<std::string, std::less<>> names;
        std::set<uint32_t> bindings{r.uniformBlockBinding};
        std::set<uint32_t> locations;
        bool sawOutputs = false;
        while (true) {
            if (!nextLine()) error("unexpected end of input, expected 'end'");
            const std::string_view keyword = line_.substr(0, line_.find(' '));
            if (keyword == "end" && line_ == "end") break;
            if (sawOutputs) error("expected 'end'");
            if (keyword == "uniform") {
                r.uniforms.push_back(uniform(r, names));
            } else if (keyword == "sampler") {
                r.samplers.push_back(sampler(names, bindings));
            } else if (keyword == "input") {
                r.vertexInputs.push_back(input(r, locations));
            } else if (keyword == "outputs") {
                split("outputs", 2);
                r.fragmentOutputs = number(1, "count");
                sawOutputs = true;
            } else {
                error("unknown line '" + std::string(keyword) + "'");
            }
        }
        if (!sawOutputs) error("missing 'outputs' line before 'end'");
        if (pos_ != text_.size()) {
            ++lineNo_;
            error("unexpected text after 'end'");
        }
        return r;
    }

  private:
    // "uniform NAME TYPE OFFSET SIZE ARRAY_COUNT ARRAY_STRIDE", in block order, inside the block.
    Uniform uniform(const Reflection& r, std::set<std::string, std::less<>>& names) {
        split("uniform", 7);
        Uniform u;
        u.name = name(1, names);
        u.type = type(2);
        u.offset = number(3, "offset");
        u.size = number(4, "size");
        u.arrayCount = number(5, "array_count");
        u.arrayStride = number(6, "array_stride");
        if (u.arrayCount == 0) error("field 'array_count': must be at least 1");
        if (u.arrayStride == 0 && u.arrayCount != 1) error("field 'array_stride': 0 for an array");
        if (!r.uniforms.empty() &&
            uint64_t{u.offset} < uint64_t{r.uniforms.back().offset} + r.uniforms.back().size)
            error("field 'offset': overlaps the previous uniform (block order)");
        if (uint64_t{u.offset} + u.size > r.uniformBlockSize)
            error("field 'size': the uniform ends past the block (size " +
                  std::to_string(r.uniformBlockSize) + ")");
        return u;
    }

    // "sampler NAME KIND BINDING", its binding used by nothing else.
    Sampler sampler(std::set<std::string, std::less<>>& names, std::set<uint32_t>& bindings) {
        split("sampler", 4);
        Sampler s;
        s.name = name(1, names);
        if (fields_[2] == "sampler2D") {
            s.kind = SamplerKind::Sampler2D;
        } else if (fields_[2] == "samplerCube") {
            s.kind = SamplerKind::SamplerCube;
        } else {
            error("field 'kind': unknown sampler kind '" + std::string(fields_[2]) + "'");
        }
        s.binding = number(3, "binding");
        if (!bindings.insert(s.binding).second)
            error("field 'binding': binding " + std::to_string(s.binding) + " already used");
        return s;
    }

    // "input NAME LOCATION TYPE": a vertex input, named and located once.
    VertexInput input(const Reflection& r, std::set<uint32_t>& locations) {
        split("input", 4);
        VertexInput v;
        std::set<std::string, std::less<>> inputNames;
        for (const VertexInput& other : r.vertexInputs) inputNames.insert(other.name);
        v.name = name(1, inputNames);
        v.location = number(2, "location");
        v.type = type(3);
        if (!locations.insert(v.location).second)
            error("field 'location': location " + std::to_string(v.location) + " already used");
        return v;
    }

    [[noreturn]] void error(const std::string& message) const {
        throw std::runtime_error(std::string(label_) + ":" + std::to_string(lineNo_) + ": " +
                                 message);
    }

    bool nextLine() {
        ++lineNo_;  // also the line reported when the input ends early
        if (pos_ >= text_.size()) return false;
        const size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) {
            line_ = text_.substr(pos_);
            pos_ = text_.size();
            error("line not terminated by a newline");
        }
        line_ = text_.substr(pos_, end - pos_);
        pos_ = end + 1;
        return true;
    }

    void expectLine(std::string_view keyword) {
        if (!nextLine()) error("unexpected end of input, expected '" + std::string(keyword) + "'");
        if (line_.substr(0, line_.find(' ')) != keyword)
            error("expected '" + std::string(keyword) + "'");
    }

    void split(std::string_view keyword, size_t count) {
        fields_.clear();
        size_t start = 0;
        while (true) {
            const size_t space = line_.find(' ', start);
            const std::string_view field = line_.substr(start, space - start);
            if (field.empty()) error("empty field (fields are separated by one space)");
            fields_.push_back(field);
            if (space == std::string_view::npos) break;
            start = space + 1;
        }
        if (fields_.size() != count) {
            std::string message(1, '\'');
            message.append(keyword).append("' takes ").append(std::to_string(count - 1));
            message.append(" fields, got ").append(std::to_string(fields_.size() - 1));
            error(message);
        }
    }

    uint32_t number(size_t index, std::string_view field) const {
        const std::string_view s = fields_[index];
        uint32_t value = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
        if (ec != std::errc() || end != s.data() + s.size() || (s.size() > 1 && s[0] == '0'))
            error("field '" + std::string(field) + "': expected an unsigned integer, got '" +
                  std::string(s) + "'");
        return value;
    }

    UniformType type(size_t index) const {
        for (size_t i = 0; i < knownTypes_; ++i)
            if (kTypeNames[i].second == fields_[index]) return kTypeNames[i].first;
        error("field 'type': unknown type '" + std::string(fields_[index]) + "'" +
              (knownTypes_ < kTypeNames.size() ? " in version 1" : ""));
    }

    std::string name(size_t index, std::set<std::string, std::less<>>& seen) const {
        const std::string_view s = fields_[index];
        if (!validName(s)) error("field 'name': invalid name '" + std::string(s) + "'");
        if (!seen.insert(std::string(s)).second)
            error("field 'name': duplicate name '" + std::string(s) + "'");
        return std::string(s);
    }

    std::string_view text_;
    std::string_view label_;
    size_t pos_ = 0;
    size_t lineNo_ = 0;
    std::string_view line_;
    std::vector<std::string_view> fields_;
    size_t knownTypes_ = kTypeNames.size();
};

}  // namespace

std::string_view uniformTypeName(UniformType type) {
    for (const auto& [t, n] : kTypeNames)
        if (t == type) return n;
    return "?";
}

std::optional<UniformType> uniformTypeNamed(std::string_view name) {
    for (const auto& [t, n] : kTypeNames)
        if (n == name) return t;
    return std::nullopt;
}

std::string_view samplerKindName(SamplerKind kind) {
    return kind == SamplerKind::SamplerCube ? "samplerCube" : "sampler2D";
}

std::string serializeReflection(const Reflection& r) {
    std::string out;
    out += kHeader;
    out += '\n';
    out += "block " + std::to_string(r.uniformBlockBinding) + " " +
           std::to_string(r.uniformBlockSize) + "\n";
    for (const Uniform& u : r.uniforms) {
        out += "uniform " + u.name + " " + std::string(uniformTypeName(u.type)) + " " +
               std::to_string(u.offset) + " " + std::to_string(u.size) + " " +
               std::to_string(u.arrayCount) + " " + std::to_string(u.arrayStride) + "\n";
    }
    for (const Sampler& s : r.samplers) {
        out += "sampler " + s.name + " " + std::string(samplerKindName(s.kind)) + " " +
               std::to_string(s.binding) + "\n";
    }
    for (const VertexInput& v : r.vertexInputs) {
        out += "input " + v.name + " " + std::to_string(v.location) + " " +
               std::string(uniformTypeName(v.type)) + "\n";
    }
    out += "outputs " + std::to_string(r.fragmentOutputs) + "\n";
    out += "end\n";
    return out;
}

Reflection parseReflection(std::string_view text, std::string_view label) {
    return Parser(text, label).run();
}

}  // namespace glsl
