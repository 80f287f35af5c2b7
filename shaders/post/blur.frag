#version 330 core
// Progressive edge blur: the 3x3 Gaussian (1 2 1 / 2 4 2 / 1 2 1) / 16 of the neighbouring
// pixels, mixed back toward the sharp image near the centre (centre sharp, edges blurred).
// The kernel's spacing is one pixel at every size (the original's 1/400 of the texture was
// 3.2 pixels across and 1.8 down at 1280x720). It is computed exactly with four bilinear
// taps at the pixel's corners: each averages a 2x2 block, and the four blocks overlap into
// the 1 2 1 weights. The sharp pixel itself is fetched, unfiltered.
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform vec2 resolution;  // size of screenTexture in pixels

out vec4 FragColor;

void main() {
    vec2 corner = 0.5 / resolution;
    vec3 blurred = 0.25 * (texture(screenTexture, TexCoords + vec2(-corner.x, -corner.y)).rgb +
                           texture(screenTexture, TexCoords + vec2(corner.x, -corner.y)).rgb +
                           texture(screenTexture, TexCoords + vec2(-corner.x, corner.y)).rgb +
                           texture(screenTexture, TexCoords + vec2(corner.x, corner.y)).rgb);
    vec3 sharp = texelFetch(screenTexture, ivec2(gl_FragCoord.xy), 0).rgb;
    float sharpness = clamp(0.7 - distance(TexCoords, vec2(0.5)), 0.0, 1.0);
    FragColor = vec4(mix(blurred, sharp, sharpness), 1.0);
}
