#version 330 core
// Sepia toning: a fixed colour matrix on each pixel (the classic Microsoft sepia weights).
in vec2 TexCoords;

uniform sampler2D screenTexture;

out vec4 FragColor;

void main() {
    vec3 c = texture(screenTexture, TexCoords).rgb;
    // Columns: the contribution of red, green and blue to (r, g, b).
    mat3 sepia = mat3(0.393, 0.349, 0.272,
                      0.769, 0.686, 0.534,
                      0.189, 0.168, 0.131);
    FragColor = vec4(sepia * c, 1.0);
}
