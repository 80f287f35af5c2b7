#version 330 core
// The overlay's vertices as Dear ImGui makes them: positions in pixels from the top left of the
// screen, texture coordinates in the font atlas, and a colour per vertex.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 texCoord;
layout(location = 2) in vec4 color;

uniform vec2 scale;      // pixels to NDC: (2 / width, -2 / height), top of the screen at y = 1
uniform vec2 translate;  // (-1, 1)

out vec2 atlasCoord;
out vec4 tint;

void main() {
    atlasCoord = texCoord;
    tint = color;
    gl_Position = vec4(position * scale + translate, 0.0, 1.0);
}
