#version 330 core
// Vertical gradient with a soft vignette, the backdrop of the operating field.
in vec2 vUv;
out vec4 fragColor;
uniform vec3 uTop;     // sRGB
uniform vec3 uBottom;  // sRGB
void main() {
  vec3 c = mix(uBottom, uTop, smoothstep(0.0, 1.0, vUv.y));
  vec2 d = vUv - vec2(0.5, 0.45);
  c *= 1.0 - 0.35 * dot(d, d);
  fragColor = vec4(c, 1.0);
}
