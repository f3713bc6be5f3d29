#version 330 core
// A triangle that covers the screen; vUv in [0, 1] across the viewport.
out vec2 vUv;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  vUv = p;
  gl_Position = vec4(2.0 * p - 1.0, 1.0, 1.0);
}
