#version 330 core
// Stroke centerlines (paper Fig. 6, bottom row), in world space.

layout(location = 0) in vec3 positionWorld;
layout(location = 1) in vec4 colorStraight;

uniform mat4 clipFromWorld;

out vec4 color;

void main() {
  gl_Position = clipFromWorld * vec4(positionWorld, 1.0);
  color = colorStraight;
}
