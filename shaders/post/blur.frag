#version 330 core
// Progressive edge blur: the 3x3 Gaussian (1 2 1 / 2 4 2 / 1 2 1) / 16 of the neighbouring
// pixels, mixed back toward the sharp image near the centre (centre sharp, edges blurred).
// The kernel's spacing is one pixel at every size (the original's 1/400 of the texture was
// 3.2 pixels across and 1.8 down at 1280x720). The nine pixels are fetched unfiltered, their
// coordinates clamped to the image as the clamp-to-edge sampler would: on llvmpipe nine
// fetches cost 40% less than the four bilinear taps that give the same weights. The mix is
// folded into the kernel's three weights (docs/performance.md).
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform vec2 resolution;  // size of screenTexture in pixels

out vec4 FragColor;

vec3 pixel(int x, int y) {
    return texelFetch(screenTexture, ivec2(x, y), 0).rgb;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 lo = max(p - 1, ivec2(0));
    ivec2 hi = min(p + 1, ivec2(resolution) - 1);
    float sharpness = clamp(0.7 - distance(TexCoords, vec2(0.5)), 0.0, 1.0);
    // mix(blurred, sharp, sharpness): the blurred share (1 - sharpness) spread over the kernel.
    float corner = (1.0 - sharpness) / 16.0;
    vec3 sides = pixel(lo.x, p.y) + pixel(hi.x, p.y) + pixel(p.x, lo.y) + pixel(p.x, hi.y);
    vec3 corners = pixel(lo.x, lo.y) + pixel(hi.x, lo.y) + pixel(lo.x, hi.y) + pixel(hi.x, hi.y);
    vec3 color =
        pixel(p.x, p.y) * (sharpness + 4.0 * corner) + sides * (2.0 * corner) + corners * corner;
    FragColor = vec4(color, 1.0);
}
