#version 330 core
// Headlight shading, translucent, premultiplied: the painting shows through the proxy.

uniform vec3 eyeWorld;
uniform vec3 forwardWorld;   // view direction, for orthographic cameras
uniform int orthographic;
uniform vec4 baseColor;      // straight RGBA; alpha is the proxy's opacity

in vec3 normal;
in vec3 pWorld;

out vec4 fragColor;

void main() {
  vec3 toEye = orthographic != 0 ? -forwardWorld : normalize(eyeWorld - pWorld);
  float facing = abs(dot(normalize(normal), toEye));
  vec3 rgb = baseColor.rgb * (0.35 + 0.65 * facing);
  fragColor = vec4(rgb * baseColor.a, baseColor.a);
}
