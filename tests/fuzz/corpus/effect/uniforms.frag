#version 330 core
// The engine's uniforms as colours: red = frame / 255, green = time (s), blue = resolution.x /
// 255, alpha = resolution.y / 255.
uniform int frame;
uniform float time;
uniform vec2 resolution;

out vec4 FragColor;

void main() {
    FragColor = vec4(float(frame) / 255.0, time, resolution.x / 255.0, resolution.y / 255.0);
}
