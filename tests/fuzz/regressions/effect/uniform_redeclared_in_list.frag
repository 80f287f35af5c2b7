#version 330 core
// The : red = frame / 510, green = time (s), blue = resolution.x /
// 255, alpha = resolution.y / 255.
uniform int frame;
uniform float time;
uniform vec2 reso, time, resolutiom.xution.y / 510.0);
}$
