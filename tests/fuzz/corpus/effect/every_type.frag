#version 330 core
// Uniforms of the types --uniform does not set, none of them set: each reads zero
// (docs/effects.md), so this is the plain picture. A refused type, or a member read at another
// offset than the engine zero-filled, would show.
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform mat2 m2;
uniform mat4x3 m43;
uniform bvec3 flags;
uniform uvec2 counts;
uniform mat3x2 m32[2];
uniform int steps;

out vec4 FragColor;

void main() {
    vec3 zero = vec3(m2[1], m43[3].z) + m43[0] + vec3(m32[1][2], float(counts.y + uint(steps)));
    FragColor = texture(screenTexture, TexCoords) + vec4(zero, 0.0);
    if (any(flags)) FragColor = vec4(1.0, 0.0, 1.0, 1.0);
}
