#version 330 core
// Declares a uniform and samplers the engine does not know: they read zero and black.
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform sampler2D noise;
uniform samplerCube environment;
uniform float gain;

out vec4 FragColor;

void main() {
    vec4 extra = texture(noise, TexCoords) + texture(environment, vec3(TexCoords, 1.0));
    FragColor = texture(screenTexture, TexCoords) + vec4(extra.rgb, 0.0) + vec4(gain);
}
