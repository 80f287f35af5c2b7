#version 330 core
// The screen, darkened by a uniform and a sampler: a program with both a block and a sampler.
in vec2 TexCoords;

uniform float time;
uniform sampler2D screenTexture;

out vec4 FragColor;

void main() {
    FragColor = vec4(texture(screenTexture, TexCoords).rgb * (0.5 + 0.5 * cos(time)), 1.0);
}
