#version 330 core
// cairo's rendering of the drawing (straight alpha), one texel per pixel
// (nearest filtering), blended over the shaded mesh.
in vec2 uv;
uniform sampler2D lines;
out vec4 fragColor;

void main() { fragColor = texture(lines, uv); }
