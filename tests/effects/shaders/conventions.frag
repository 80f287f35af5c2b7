#version 330 core
// What else a GL fragment shader observes: red = gl_FragCoord.z (0.5 for the full-screen
// triangle at z = 0 in GL), green = derivatives along +y positive (GL's window y is up),
// blue = gl_FrontFacing.
in vec2 TexCoords;

out vec4 FragColor;

void main() {
    bool up = dFdy(gl_FragCoord.y) > 0.0 && dFdy(TexCoords.y) > 0.0 && dFdx(gl_FragCoord.x) > 0.0;
    FragColor = vec4(gl_FragCoord.z, up ? 1.0 : 0.0, gl_FrontFacing ? 1.0 : 0.0, 1.0);
}
