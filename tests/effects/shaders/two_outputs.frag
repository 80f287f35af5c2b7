#version 330 core
layout(location = 0) out vec4 colour;
layout(location = 1) out vec4 extra;

void main() {
    colour = vec4(1.0);
    extra = vec4(0.0);
}
