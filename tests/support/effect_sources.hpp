// Effect sources that tests of more than one layer compile: the GLSL compiler's (tests/glsl)
// and the engine's pipelines (tests/shaders).
#pragma once

namespace crystals::test {

// A generator effect: it declares screenTexture and never samples it, so the reflection has no
// sampler and the pipeline layout only the uniform block.
inline constexpr const char* kGeneratorWithUnusedSampler = R"(#version 330 core
in vec2 TexCoords;
uniform sampler2D screenTexture;
uniform float time;
out vec4 FragColor;
void main() { FragColor = vec4(TexCoords, 0.5 + 0.5 * sin(time), 1.0); }
)";

}  // namespace crystals::test
