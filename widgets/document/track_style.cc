#include "widgets/document/track_style.h"

#include <cstdint>

namespace swarmtrack {

QColor TrackColor(TrackId id) {
  // SplitMix64 finaliser: neighbouring ids get unrelated hues.
  uint64_t z = static_cast<uint64_t>(id) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const int hue = static_cast<int>(z % 360);
  // Avoid the selection's yellow so highlighted tracks stand out.
  const int shifted_hue = (hue >= 35 && hue < 75) ? hue + 50 : hue;
  const int saturation = 170 + static_cast<int>((z >> 16) % 70);
  const int value = 200 + static_cast<int>((z >> 24) % 55);
  return QColor::fromHsv(shifted_hue, saturation, value);
}

}  // namespace swarmtrack
