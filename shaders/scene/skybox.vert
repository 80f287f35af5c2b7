#version 330 core
// Skybox vertex shader: a unit cube around the camera, drawn at the far plane.
layout(location = 0) in vec3 position;

uniform mat4 proj;
uniform mat4 view;  // rotation only: the engine removes the translation

out vec3 direction;

void main() {
    direction = position;
    // z = w: depth exactly 1 after the perspective divide, behind everything else.
    gl_Position = (proj * view * vec4(position, 1.0)).xyww;
}
