#version 330 core
// Paints each pixel with its own coordinates: red = gl_FragCoord.y (the row counted from the
// bottom, as in GL), blue = gl_FragCoord.x, green = TexCoords.y.
in vec2 TexCoords;

out vec4 FragColor;

void main() {
    FragColor = vec4(floor(gl_FragCoord.y) / 255.0, TexCoords.y, floor(gl_FragCoord.x) / 255.0,
                     1.0);
}
