#version 330 core
layout(origin_upper_left) in vec4 gl_FragCoord;
out vec4 FragColor;

void main() {
    FragColor = vec4(gl_FragCoord.y / 90.0);
}
