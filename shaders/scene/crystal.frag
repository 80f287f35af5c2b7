#version 330 core
// Crystal fragment shader: Phong lighting in world space, combined with the skybox seen
// along the reflected and the refracted view ray.
in vec3 worldPosition;
in vec3 worldNormal;

uniform vec3 lightPosition;
uniform vec3 eyePosition;
uniform vec3 ambient;
uniform float refractionRatio;  // 1 / 1.33: air to water
uniform float refractionMix;    // weight of the lit, refracted colour against the reflected one
uniform samplerCube skybox;

out vec4 FragColor;

void main() {
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(lightPosition - worldPosition);
    vec3 V = normalize(eyePosition - worldPosition);
    vec3 R = reflect(-L, N);
    vec3 lit = ambient + 0.5 * max(dot(N, L), 0.0) + 0.5 * pow(max(dot(V, R), 0.0), 128.0);

    // Incident ray from the eye to the surface.
    vec3 I = normalize(worldPosition - eyePosition);
    vec3 reflected = texture(skybox, reflect(I, N)).rgb;
    vec3 refracted = texture(skybox, refract(I, N, refractionRatio)).rgb;

    vec3 color = lit * refracted * refractionMix + reflected * (1.0 - refractionMix);
    FragColor = vec4(color, 1.0);
}
