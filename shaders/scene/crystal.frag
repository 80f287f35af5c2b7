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
    // The highlight's power 128 as seven squarings: llvmpipe makes pow() an exp2 of a log2,
    // several times the instructions (2.5% of a turning frame's CPU time; the same pixels).
    float highlight = max(dot(V, R), 0.0);
    highlight *= highlight;  // ^2
    highlight *= highlight;  // ^4
    highlight *= highlight;  // ^8
    highlight *= highlight;  // ^16
    highlight *= highlight;  // ^32
    highlight *= highlight;  // ^64
    highlight *= highlight;  // ^128
    vec3 lit = ambient + 0.5 * max(dot(N, L), 0.0) + 0.5 * highlight;

    // Incident ray from the eye to the surface.
    vec3 I = normalize(worldPosition - eyePosition);
    vec3 reflected = texture(skybox, reflect(I, N)).rgb;
    vec3 refracted = texture(skybox, refract(I, N, refractionRatio)).rgb;

    vec3 color = lit * refracted * refractionMix + reflected * (1.0 - refractionMix);
    FragColor = vec4(color, 1.0);
}
