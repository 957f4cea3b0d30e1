#include "paint/stroke_seed.h"

#include <bit>
#include <string>

namespace overcoat {
namespace {

// FNV-1a over 64-bit words and strings: fixed by its definition, so seeds do not depend on
// the standard library's std::hash.
class IdentityHash {
 public:
  void add(std::uint64_t word) {
    for (int byte = 0; byte < 8; ++byte) {
      h_ ^= (word >> (8 * byte)) & 0xffu;
      h_ *= 0x100000001b3ull;
    }
  }
  void add(double v) { add(std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)); }  // -0 is 0
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    for (unsigned char c : s) {
      h_ ^= c;
      h_ *= 0x100000001b3ull;
    }
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

// splitmix64's finaliser: neighbouring inputs give unrelated seeds.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t strokeIdentity(const ScriptAction& stroke) {
  IdentityHash h;
  h.add(stroke.camera);
  h.add(stroke.proxy);
  h.add(static_cast<std::uint64_t>(stroke.tool.tool));
  h.add(stroke.tool.level);
  h.add(stroke.tool.endLevel);
  h.add(static_cast<std::uint64_t>(stroke.sPixels.size()));
  for (std::size_t i = 0; i < stroke.sPixels.size(); ++i) {
    h.add(stroke.sPixels[i].x());
    h.add(stroke.sPixels[i].y());
    h.add(i < stroke.pressure.size() ? stroke.pressure[i] : 1.0);
  }
  return h.value();
}

std::uint64_t strokeJitterSeed(std::uint64_t paintingSeed, std::uint64_t identity, std::size_t occurrence) {
  return mix(mix(mix(paintingSeed) ^ identity) + static_cast<std::uint64_t>(occurrence)) >> 11;
}

std::uint64_t StrokeSeeder::next(const ScriptAction& stroke) {
  const std::uint64_t identity = strokeIdentity(stroke);
  return strokeJitterSeed(paintingSeed_, identity, seen_[identity]++);
}

}  // namespace overcoat
