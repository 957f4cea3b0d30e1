#pragma once
// A generated painting of any size for scale.million_strokes: a unit-sphere proxy painted from
// six orbit cameras with strokes shaped as an artist's (12-30 input points, 16-30 pixels long,
// 4-12 pixels wide, so about 30 splats each; 60% level set on levels up to 0.1, 25% hair and
// 15% feathers rising to 0.07-0.17). The strokes are placed where they would embed: each
// input point's view ray meets the sphere of radius 1 + level, so the painting renders and
// re-embeds as a painted one does, without paying the embedding of a million strokes to make
// it. Fixed seed: the same count gives the same painting.

#include <cstdint>
#include <string>

#include "paint/painting.h"

namespace overcoat::bench {

// Writes folder/scale_proxy.obj (the folder must exist; an icosphere of 20,480 triangles) and
// returns the painting whose proxy "sphere" is that file. Throws IoError when it cannot write.
Painting makeScalePainting(std::size_t strokes, const std::string& folder, std::uint64_t seed = 2011);

}  // namespace overcoat::bench
