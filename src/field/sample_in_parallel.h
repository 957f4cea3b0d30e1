#pragma once
// The one parallel sampling loop: CanvasField::sampleBatch runs it over a vector, and callers
// with arrays of their own (the Python module's numpy arrays) run it over those in place.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

#include "field/canvas_field.h"

namespace overcoat {

// Samples `count` points of `field` in parallel: pointAt(i) gives point i (world units) and
// store(i, sample) takes its sample; both are called from worker threads, each i once.
// Neighbouring points of a batch are usually close, so each chunk shares one query hint.
template <typename PointAt, typename Store>
void sampleInParallel(const CanvasField& field, std::size_t count, PointAt&& pointAt, Store&& store) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 64), [&](const tbb::blocked_range<std::size_t>& range) {
    FieldQueryHint hint;
    for (std::size_t i = range.begin(); i != range.end(); ++i) store(i, field.sample(pointAt(i), &hint));
  });
}

}  // namespace overcoat
