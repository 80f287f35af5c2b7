#version 330 core
// Skybox fragment shader: the cubemap seen along the cube's direction.
in vec3 direction;

uniform samplerCube skybox;
uniform float skyLod;  // level of detail for the whole sky, from the engine

out vec4 FragColor;

void main() {
    FragColor = textureLod(skybox, direction, skyLod);
}
