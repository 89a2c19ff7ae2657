#version 330 core
// The mesh in the pipeline's working space. `viewProjection` is built on the
// CPU from photic::Projector's mapping (viewport.cpp), so a vertex lands on
// the pixel the line drawing puts it at.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 tint;  // rgb and how strongly it covers the shading

uniform mat4 viewProjection;

// EYE_LIGHT (defined by the program for the eye-point main light under
// perspective) adds the surface position the light direction needs; without
// it the fragment stage gets one attribute fewer, which matters to software GL.
#ifdef EYE_LIGHT
out vec3 worldPosition;
#endif
out vec3 worldNormal;
out vec4 vertexTint;

void main() {
#ifdef EYE_LIGHT
  worldPosition = position;
#endif
  worldNormal = normal;
  vertexTint = tint;
  gl_Position = viewProjection * vec4(position, 1.0);
}
