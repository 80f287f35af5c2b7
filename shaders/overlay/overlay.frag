#version 330 core
// The overlay's pixels: the vertex colour times the font atlas (white where there is no glyph).
in vec2 atlasCoord;
in vec4 tint;

uniform sampler2D fontAtlas;

out vec4 fragColor;

void main() {
    fragColor = tint * texture(fontAtlas, atlasCoord);
}
