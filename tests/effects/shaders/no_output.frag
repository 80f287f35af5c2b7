#version 330 core
// No fragment output: what it draws is undefined, so it is refused.
in vec2 TexCoords;

uniform sampler2D screenTexture;

void main() {
    vec4 c = texture(screenTexture, TexCoords);
    if (c.r > 2.0) discard;
}
