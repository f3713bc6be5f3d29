#version 330 core
// The drape under the scene: a centimetre grid that fades into the backdrop, with the shadows
// of the thread and the shapes.
in vec3 vWorld;
in vec3 vNormal;
in vec3 vColor;
out vec4 fragColor;
uniform vec3 uEye;
uniform vec3 uLightDir;
uniform mat4 uLightViewProj;
uniform sampler2DShadow uShadowMap;
uniform float uShadowTexel;
uniform int uShadows;
uniform vec3 uFloorCentre;
uniform float uFloorRadius;
uniform vec3 uAxisU;          // grid directions in the floor plane
uniform vec3 uAxisV;
uniform float uGridSpacing;   // [m] between minor lines; the texture tile spans five
uniform sampler2D uGrid;      // mipmapped tile: minor lines (red channel) and major (green)
uniform vec3 uTop;            // backdrop colours, to fade into
uniform vec3 uBottom;
uniform vec2 uViewport;

// One bilinear comparison (2x2 texels): the floor covers most of the screen, and a software
// renderer pays for every tap.
float shadowFactor(vec3 p) {
  if (uShadows == 0) return 1.0;
  vec4 s = uLightViewProj * vec4(p, 1.0);
  vec3 c = s.xyz / s.w * 0.5 + 0.5;
  if (c.x < 0.0 || c.x > 1.0 || c.y < 0.0 || c.y > 1.0 || c.z > 1.0) return 1.0;
  return texture(uShadowMap, vec3(c.xy, c.z - 0.002));
}

void main() {
  vec3 n = normalize(vNormal);
  vec3 albedo = pow(vColor, vec3(2.2));
  vec2 g = vec2(dot(vWorld - uFloorCentre, uAxisU), dot(vWorld - uFloorCentre, uAxisV)) / (5.0 * uGridSpacing);
  vec2 lines = texture(uGrid, g).rg;
  albedo *= 1.0 + 0.18 * lines.r + 0.30 * lines.g;
  float key = max(dot(n, uLightDir), 0.0);
  float shadow = shadowFactor(vWorld);
  vec3 c = albedo * (0.32 + 0.80 * key * mix(0.30, 1.0, shadow));
  c = pow(c, vec3(1.0 / 2.2));
  vec2 uv = gl_FragCoord.xy / uViewport;
  vec3 back = mix(uBottom, uTop, smoothstep(0.0, 1.0, uv.y));
  vec2 d = uv - vec2(0.5, 0.45);
  back *= 1.0 - 0.35 * dot(d, d);
  float fade = smoothstep(0.45 * uFloorRadius, uFloorRadius, distance(vWorld, uFloorCentre));
  fragColor = vec4(mix(c, back, fade), 1.0);
}
