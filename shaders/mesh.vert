#version 330 core
// Rigid shapes and markers: world-space (or model-space with uModel) positions and normals.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProj;
uniform mat4 uModel;
out vec3 vWorld;
out vec3 vNormal;
out vec3 vColor;
uniform vec3 uColor;  // sRGB
void main() {
  vec4 w = uModel * vec4(aPosition, 1.0);
  vWorld = w.xyz;
  vNormal = mat3(uModel) * aNormal;
  vColor = uColor;
  gl_Position = uViewProj * w;
}
