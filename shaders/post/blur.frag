#version 330 core
// Progressive edge blur: a 3x3 Gaussian, mixed back toward the sharp image near the centre.
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform vec2 resolution;  // size of screenTexture in pixels

out vec4 FragColor;

void main() {
    // About 1/400 of the height (the original's offset at 720 lines), at least one pixel,
    // the same in both directions.
    vec2 offset = vec2(max(1.0, resolution.y / 400.0)) / resolution;

    vec3 blurred = vec3(0.0);
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            float weight = float((2 - abs(x)) * (2 - abs(y)));  // 1 2 1 / 2 4 2 / 1 2 1
            blurred += weight * texture(screenTexture, TexCoords + vec2(x, y) * offset).rgb;
        }
    }
    blurred /= 16.0;

    vec3 sharp = texture(screenTexture, TexCoords).rgb;
    float sharpness = clamp(0.7 - distance(TexCoords, vec2(0.5)), 0.0, 1.0);
    FragColor = vec4(mix(blurred, sharp, sharpness), 1.0);
}
