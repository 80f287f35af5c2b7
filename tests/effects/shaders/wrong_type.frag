#version 330 core
uniform int time;
out vec4 FragColor;

void main() {
    FragColor = vec4(float(time));
}
