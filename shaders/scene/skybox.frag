#version 330 core
// Skybox fragment shader: the cubemap seen along the cube's direction.
in vec3 direction;

uniform samplerCube skybox;

out vec4 FragColor;

void main() {
    FragColor = texture(skybox, direction);
}
