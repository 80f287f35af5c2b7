// What a GL 3.3 fragment shader can ask for that Vulkan cannot give, found in its source before
// compiling, and the one adaptation of our own full-screen vertex stage. Shared by the engine's
// run-time compiles (--effect, --shader-dir) and `resgen bake`, which link the layer glsl.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "glsl/program.hpp"

namespace glsl {

// The source with comments blanked out (newlines kept, so lines still count).
inline std::string withoutComments(std::string_view text) {
    std::string out(text);
    for (size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            for (; i < out.size() && out[i] != '\n'; ++i) out[i] = ' ';
        } else if (out[i] == '/' && out[i + 1] == '*') {
            size_t j = i;
            for (; j < out.size() && !(out[j] == '*' && j + 1 < out.size() && out[j + 1] == '/');
                 ++j)
                if (out[j] != '\n') out[j] = ' ';
            for (size_t k = j; k < out.size() && k < j + 2; ++k) out[k] = ' ';
            i = j + 1;
        }
    }
    return out;
}

// Throws CompileError ("path:line: message", one per use) for the gl_FragCoord layout
// qualifiers: Vulkan has no lower-left origin mode (the engine gives GL's default origin by
// keeping images bottom-up, so origin_upper_left would silently stay at the bottom) and forbids
// PixelCenterInteger.
inline void checkGlOnlyFeatures(std::string_view source, const std::string& path) {
    const std::string text = withoutComments(source);
    std::vector<std::string> errors;
    auto isIdent = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_';
    };
    struct Rule {
        std::string_view word, message;
    };
    const Rule rules[] = {
        {"origin_upper_left",
         "layout(origin_upper_left) on gl_FragCoord is not supported on Vulkan: gl_FragCoord "
         "keeps GL's default lower-left origin; use resolution.y - gl_FragCoord.y instead"},
        {"pixel_center_integer",
         "layout(pixel_center_integer) on gl_FragCoord is not supported on Vulkan: pixel centres "
         "stay at .5 as GL's default; use gl_FragCoord.xy - 0.5 instead"},
    };
    for (const Rule& rule : rules) {
        for (size_t at = text.find(rule.word); at != std::string::npos;
             at = text.find(rule.word, at + 1)) {
            const size_t end = at + rule.word.size();
            if ((at > 0 && isIdent(text[at - 1])) || (end < text.size() && isIdent(text[end])))
                continue;
            const size_t line =
                1 + static_cast<size_t>(std::count(
                        text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
            errors.push_back(path + ":" + std::to_string(line) + ": " + std::string(rule.message));
        }
    }
    if (!errors.empty()) throw CompileError(errors);
}

// Our post/fullscreen.vert for a fragment shader `fragment`: a generator effect that never
// mentions TexCoords gets the vertex stage with TexCoords as a plain global, so that no vertex
// output goes unconsumed (a validation warning on Vulkan, nothing on GL).
inline std::string fullscreenVertexFor(std::string vertex, std::string_view fragment) {
    if (withoutComments(fragment).find("TexCoords") != std::string::npos) return vertex;
    const size_t at = vertex.find("out vec2 TexCoords;");
    if (at != std::string::npos) vertex.erase(at, 4);
    return vertex;
}

// The effects' draw feeds no vertex attribute: one full-screen triangle built from gl_VertexID
// (0, 1, 2), as post/fullscreen.vert does. A vertex stage that takes an input would read
// undefined values (transparent black on lavapipe). Empty when the program has none, else one
// "VERTEX_PATH: vertex input 'NAME' (TYPE, location N) is not fed: ..." line per input.
inline std::string effectVertexInputProblem(const Reflection& r, const std::string& vertexPath) {
    std::string problem;
    for (const VertexInput& in : r.vertexInputs)
        problem += (problem.empty() ? "" : "\n") + vertexPath + ": vertex input '" + in.name +
                   "' (" + std::string(uniformTypeName(in.type)) + ", location " +
                   std::to_string(in.location) +
                   ") is not fed: the engine draws an effect as one full-screen triangle with no "
                   "vertex attributes, only gl_VertexID (0, 1, 2), as post/fullscreen.vert uses";
    return problem;
}

}  // namespace glsl
