#version 330 core
// A vignette placed with gl_FragCoord, lopsided on purpose: the picture also darkens toward
// the bottom, so an origin at the top would show.
in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform vec2 resolution;

out vec4 FragColor;

void main() {
    vec2 p = gl_FragCoord.xy / resolution;
    float shade = clamp(1.0 - 1.2 * length(p - vec2(0.5)), 0.0, 1.0) * (0.25 + 0.75 * p.y);
    FragColor = vec4(texture(screenTexture, TexCoords).rgb * shade, 1.0);
}
