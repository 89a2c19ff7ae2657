#version 330 core
// The shading styles of src/render/styles.cpp (shadeColor) and
// docs/shading.md, evaluated per fragment with the same constants (they are
// uploaded from photic::ShadingParameters, not repeated here). Colours are
// display values: no gamma conversion, as in the software rasteriser.
#ifdef EYE_LIGHT
in vec3 worldPosition;
#endif
in vec3 worldNormal;
in vec4 vertexTint;

uniform int style;          // 0 lambert, 1 toon, 2 gooch, 3 hemisphere, 4 flat (ShadingStyle order)
uniform vec3 baseColor;
uniform float ambient;
uniform int toonBands;
uniform vec3 goochBlue;
uniform vec3 goochYellow;
uniform float goochAlpha;
uniform float goochBeta;
uniform vec3 skyColor;
uniform vec3 groundColor;
uniform vec3 hemisphereUp;  // the camera's image-plane up
uniform vec3 lightDirection;  // toward the light: the headlight (or any main light under orthographic)
uniform vec3 eye;             // EYE_LIGHT (eye-point light under perspective): l = normalize(eye - p)
uniform bool twoSided;

out vec4 fragColor;

vec3 shade(vec3 n, vec3 l, vec3 up) {
  float nl = dot(n, l);  // unclamped: Gooch uses its negative half
  if (style == 0) return baseColor * (ambient + (1.0 - ambient) * max(0.0, nl));
  if (style == 1) {
    float t = clamp(nl, 0.0, 1.0);
    int k = min(toonBands - 1, int(floor(t * float(toonBands))));
    float level = float(k + 1) / float(toonBands);
    return baseColor * (ambient + (1.0 - ambient) * level);
  }
  if (style == 2) {
    vec3 cool = goochBlue + goochAlpha * baseColor;
    vec3 warm = goochYellow + goochBeta * baseColor;
    return mix(cool, warm, 0.5 * (1.0 + clamp(nl, -1.0, 1.0)));
  }
  if (style == 3) return baseColor * mix(groundColor, skyColor, 0.5 * (1.0 + clamp(dot(n, up), -1.0, 1.0)));
  return vec3(1.0);
}

void main() {
  vec3 n = normalize(worldNormal);
  // A face seen from behind is lit with its normal turned toward the viewer
  // (the rasteriser's two-sided rule: screen-space winding decides).
  if (twoSided && !gl_FrontFacing) n = -n;
#ifdef EYE_LIGHT
  vec3 l = normalize(eye - worldPosition);
#else
  vec3 l = lightDirection;
#endif
  vec3 c = clamp(shade(n, l, hemisphereUp), 0.0, 1.0);
  fragColor = vec4(mix(c, vertexTint.rgb, vertexTint.a), 1.0);
}
