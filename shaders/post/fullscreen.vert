#version 330 core
// One triangle covering the whole screen, built from gl_VertexID: no vertex input.
// Vertices 0, 1, 2 are at (-1, -1), (3, -1), (-1, 3); the visible square is [-1, 1]^2.
out vec2 TexCoords;  // GL convention: (0, 0) is the bottom left of the screen

void main() {
    vec2 pos = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
    TexCoords = (pos + 1.0) / 2.0;
    gl_Position = vec4(pos, 0.0, 1.0);
}
