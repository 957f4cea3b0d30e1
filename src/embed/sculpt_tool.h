#pragma once
// The sculpt tool (paper 3.4): an embedded centerline becomes a sculpt stroke whose kernel
// moves the surface by the height the artist chose.

#include <vector>

#include "field/proxy_field.h"

namespace overcoat {

// The sculpt stroke along centerlineWorld (world units) with radius radiusWorld (world
// units) moving the level through the centerline by heightWorld along the gradient
// (negative: inward). Throws ArgumentError for an empty or non-finite centerline, a
// non-positive radius, or a height that is not finite or not below the radius.
//
// K is measured on `field` as it is now (before the stroke is added): the field's change
// over the height along the gradient (ProxyField::amplitudeForHeight, DESIGN.md §2), so a
// bump is as high over earlier sculpting as over bare proxy. It is then divided by
// C(|height|, R): the kernel is only C(h/R) < 1 at the raised surface, and without the
// division a bump would fall short of its height (by 22% for h = 0.4 R). |K| is held to
// kMaxSculptAmplitudePerRadius x R (field/sculpt_kernel.h): taller asks (about 0.39 R on
// a unit-slope field, less over steep earlier sculpting) rise as far as that K takes them.
SculptStroke makeSculptStroke(const ProxyField& field, std::vector<Vec3> centerlineWorld, double heightWorld,
                              double radiusWorld);

}  // namespace overcoat
