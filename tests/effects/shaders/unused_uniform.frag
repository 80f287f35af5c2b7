#version 330 core
// Inversion, with a uniform declared but unused (as after commenting out the line using it):
// the program has no location for it, as in GL, and runs.
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform float time;
uniform vec2 resolution;

out vec4 FragColor;

void main() {
    FragColor = vec4(1.0 - texture(screenTexture, TexCoords).rgb, 1.0);  // + 0.0 * time
}
