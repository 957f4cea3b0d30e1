#version 330 core
// The proxy preview mesh (display only), in world space.

layout(location = 0) in vec3 positionWorld;
layout(location = 1) in vec3 normalWorld;

uniform mat4 clipFromWorld;

out vec3 normal;
out vec3 pWorld;

void main() {
  gl_Position = clipFromWorld * vec4(positionWorld, 1.0);
  normal = normalWorld;
  pWorld = positionWorld;
}
