#version 330 core
// A syntax error on line 6: the missing semicolon.
out vec4 FragColor;

void main() {
    FragColor = vec4(1.0) vec4(0.0);
}
