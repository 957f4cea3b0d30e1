// Brush masks: coverage 0..1 at brush coordinates q (x along the stroke, y across, the
// unit disc is the brush's diameter). Layers 0-4 are the shapes, the rest tip images. aa is the anti-aliasing ramp width in brush units
// (one pixel = 1 / radius in pixels). The formulas are those of src/render/brush_textures.cpp,
// which samples them into the texture layers; OVERCOAT_TEXTURED_MASKS reads those layers
// instead (what GPUs do fastest), otherwise they are evaluated here (llvmpipe: cheaper than
// a texture fetch, measured in docs/rendering.md).

uniform vec3 bristleWaves[3];  // frequency (radians per unit), phase (radians), amplitude

#ifdef OVERCOAT_TEXTURED_MASKS
uniform sampler2DArray brushes;

float brushMask(float layer, vec2 q, float aa) {
  return texture(brushes, vec3(0.5 + 0.5 * q, layer)).r;
}
#else
uniform sampler2DArray brushes;  // its layers past the square: the brush tip images

// A tip image, with an explicit level of detail (the tile compositor samples it in a loop,
// where derivatives mean nothing): one pixel is aa brush units, aa / 2 of the texture.
float tipMask(float layer, vec2 q, float aa) {
  float texelsPerPixel = 0.5 * aa * float(textureSize(brushes, 0).x);
  return textureLod(brushes, vec3(0.5 + 0.5 * q, layer), log2(max(texelsPerPixel, 1.0))).r;
}

float brushMask(float layer, vec2 q, float aa) {
#ifdef OVERCOAT_BRUSH_TIPS
  // Compiled in only for paintings with tips: the branch alone made llvmpipe's frames 30%
  // slower (docs/rendering.md).
  if (layer > 4.5) return tipMask(layer, q, aa);
#endif
  vec2 a = abs(q);
  float r = length(q);
  float soft = 1.0 - smoothstep(0.3, 1.0, r);
  float hard = clamp((1.0 - r) / aa + 0.5, 0.0, 1.0);
  float flatTip = clamp(0.5 - (length(max(a - vec2(0.24, 0.88), 0.0)) - 0.06) / aa, 0.0, 1.0);
  float streak = 0.5;
  for (int k = 0; k < 3; ++k) {
    // A wave finer than two pixels cannot be shown: fade it rather than alias.
    float period = 6.28318531 / (bristleWaves[k].x * aa);
    float phase = (bristleWaves[k].x * q.y + bristleWaves[k].y) * 0.159154943 + 0.25;  // in turns
    float wave = 1.0 - 4.0 * abs(fract(phase) - 0.5);  // a triangle wave: cheaper than sin, as streaky
    streak += bristleWaves[k].z * clamp(0.5 * (period - 2.0), 0.0, 1.0) * wave;
  }
  float bristle = clamp(streak, 0.0, 1.0) * (1.0 - smoothstep(0.55, 1.0, r));
  float square = clamp((1.0 - max(a.x, a.y)) / aa + 0.5, 0.0, 1.0);
  // Selected, not branched: llvmpipe would run every branch anyway.
  return layer < 0.5 ? soft : layer < 1.5 ? hard : layer < 2.5 ? flatTip : layer < 3.5 ? bristle : square;
}
#endif
