#version 330 core
// A time-driven wave of light across the picture.
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform float time;

out vec4 FragColor;

void main() {
    float wave = 0.5 + 0.5 * sin(gl_FragCoord.x * 0.15 + time * 6.0);
    FragColor = vec4(texture(screenTexture, TexCoords).rgb * wave, 1.0);
}
