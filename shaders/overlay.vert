#version 330 core
// The line overlay: a rectangle of the view, given in the view's pixels
// (origin top-left, y down, as photic::Projector and cairo count them),
// drawn as a four-vertex triangle strip without vertex buffers.
uniform vec4 rect;      // x, y, width, height of the overlay in view pixels
uniform vec2 viewSize;  // the view's width and height in pixels

out vec2 uv;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  vec2 pixel = rect.xy + corner * rect.zw;
  uv = corner;  // row 0 of the texture is the top row of the image
  gl_Position = vec4(2.0 * pixel.x / viewSize.x - 1.0, 1.0 - 2.0 * pixel.y / viewSize.y, 0.0, 1.0);
}
