#version 330 core
// Pass-through effect.
in vec2 TexCoords;

uniform sampler2D screenTexture;

out vec4 FragColor;

void main() {
    FragColor = texture(screenTexture, TexCoords);
}
