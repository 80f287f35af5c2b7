#version 330 core
// Its own uniforms as the colour: tint * gain, black while nothing sets them (--uniform).
uniform vec3 tint;
uniform float gain;

out vec4 FragColor;

void main() {
    FragColor = vec4(tint * gain, 1.0);
}
