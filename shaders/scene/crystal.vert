#version 330 core
// Crystal vertex shader: world-space position and normal for per-fragment Phong shading.
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texCoord;
layout(location = 2) in vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 proj;
uniform mat3 normalMatrix;  // inverse transpose of model's upper 3x3, computed by the engine

out vec3 worldPosition;
out vec3 worldNormal;

void main() {
    vec4 world = model * vec4(position, 1.0);
    worldPosition = world.xyz;
    worldNormal = normalMatrix * normal;
    gl_Position = proj * view * world;
}
