#version 330 core
// The thread tube: each vertex sits on a ring around its centreline point. The radius is the
// thread's, widened to a minimum on-screen size so that a 0.25 mm suture stays visible.
layout(location = 0) in vec3 aCentre;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
layout(location = 3) in float aRadius;
uniform mat4 uViewProj;
uniform vec3 uEye;              // the viewing camera's eye, also in the shadow pass
uniform float uMinRadiusPerDistance;  // minimum radius [m] per metre of distance to the eye
out vec3 vWorld;
out vec3 vNormal;
out vec3 vColor;
void main() {
  float r = max(aRadius, uMinRadiusPerDistance * distance(aCentre, uEye));
  vec3 p = aCentre + r * aNormal;
  vWorld = p;
  vNormal = aNormal;
  vColor = aColor;
  gl_Position = uViewProj * vec4(p, 1.0);
}
