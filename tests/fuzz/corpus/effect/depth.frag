#version 330 core
// The scene depth: red where it is exactly 1.0 (the sky), green where nearer, blue the depth.
in vec2 TexCoords;

uniform sampler2D depthTexture;

out vec4 FragColor;

void main() {
    float d = texture(depthTexture, TexCoords).r;
    FragColor = vec4(d == 1.0 ? 1.0 : 0.0, d < 1.0 ? 1.0 : 0.0, d, 1.0);
}
