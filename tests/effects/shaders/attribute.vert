#version 330 core
// A vertex stage that takes an attribute: the effects' draw feeds none (it draws from
// gl_VertexID), so an effect built on it is refused.
layout(location = 0) in vec2 corner;
out vec2 TexCoords;

void main() {
    TexCoords = corner * 0.5 + 0.5;
    gl_Position = vec4(corner, 0.0, 1.0);
}
