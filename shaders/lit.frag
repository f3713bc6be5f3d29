#version 330 core
// Soft studio lighting: a hemisphere ambient, a key light with a filtered shadow map and a fill
// light; colours arrive in sRGB and are lit in linear space.
in vec3 vWorld;
in vec3 vNormal;
in vec3 vColor;
out vec4 fragColor;
uniform vec3 uEye;
uniform vec3 uLightDir;   // towards the key light, unit
uniform vec3 uFillDir;    // towards the fill light, unit
uniform mat4 uLightViewProj;
uniform sampler2DShadow uShadowMap;
uniform float uShadowTexel;
uniform int uShadows;
uniform float uSpecular;
uniform float uShininess;
uniform float uAlpha;

float shadowFactor(vec3 p, vec3 n) {
  if (uShadows == 0) return 1.0;
  vec4 s = uLightViewProj * vec4(p + n * 2.0 * uShadowTexel, 1.0);
  vec3 c = s.xyz / s.w * 0.5 + 0.5;
  if (c.x < 0.0 || c.x > 1.0 || c.y < 0.0 || c.y > 1.0 || c.z > 1.0) return 1.0;
  // Four bilinear comparisons on a rotated grid: a soft edge for a quarter of a 5x5 kernel.
  float r = uShadowTexel * 1.5;
  float z = c.z - 0.0015;
  float lit = texture(uShadowMap, vec3(c.xy + vec2(-0.4, -1.2) * r, z))
            + texture(uShadowMap, vec3(c.xy + vec2(1.2, -0.4) * r, z))
            + texture(uShadowMap, vec3(c.xy + vec2(0.4, 1.2) * r, z))
            + texture(uShadowMap, vec3(c.xy + vec2(-1.2, 0.4) * r, z));
  return 0.25 * lit;
}

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uEye - vWorld);
  if (dot(n, v) < 0.0) n = -n;
  vec3 albedo = pow(vColor, vec3(2.2));
  float sky = 0.5 + 0.5 * n.z;
  vec3 ambient = albedo * mix(vec3(0.10, 0.10, 0.11), vec3(0.34, 0.36, 0.40), sky);
  float shadow = shadowFactor(vWorld, n);
  float key = max(dot(n, uLightDir), 0.0);
  float fill = max(dot(n, uFillDir), 0.0);
  vec3 h = normalize(uLightDir + v);
  float spec = uSpecular * pow(max(dot(n, h), 0.0), uShininess) * step(0.0, key);
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.18;
  vec3 c = ambient + shadow * (albedo * key * vec3(1.0, 0.97, 0.92) * 1.05 + vec3(spec))
         + albedo * fill * vec3(0.55, 0.62, 0.75) * 0.30 + rim * albedo;
  fragColor = vec4(pow(c, vec3(1.0 / 2.2)), uAlpha);
}
