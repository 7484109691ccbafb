#include "core/simulation/random.h"

#include "core/base/error.h"

#include <cmath>

namespace swarmtrack {

uint64_t MixSeed(uint64_t value) {
  value += 0x9E3779B97F4A7C15ull;
  value = (value ^ (value >> 30)) * 0xBF58476D1CE4E5B9ull;
  value = (value ^ (value >> 27)) * 0x94D049BB133111EBull;
  return value ^ (value >> 31);
}

uint64_t StreamSeed(uint64_t seed, uint64_t stream, uint64_t index) {
  return MixSeed(MixSeed(MixSeed(seed) ^ stream) ^ index);
}

double Random::Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

uint64_t Random::UniformIndex(uint64_t count) {
  ST_CHECK(count > 0, "UniformIndex needs a positive count");
  // Reject the top partial block of the 2^64 range so every index is equally likely.
  const uint64_t limit = ~uint64_t{0} - (~uint64_t{0} % count);
  uint64_t value = engine_();
  while (value >= limit) value = engine_();
  return value % count;
}

double Random::Normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  double u = 0, v = 0, s = 0;
  do {
    u = 2 * Uniform() - 1;
    v = 2 * Uniform() - 1;
    s = u * u + v * v;
  } while (s >= 1 || s == 0);
  const double factor = std::sqrt(-2 * std::log(s) / s);
  spare_normal_ = v * factor;
  has_spare_normal_ = true;
  return u * factor;
}

int64_t Random::Poisson(double mean) {
  ST_CHECK(mean >= 0 && std::isfinite(mean), "Poisson needs a finite mean >= 0");
  int64_t count = 0;
  double time = 0;
  while (true) {
    time -= std::log(1 - Uniform());  // exponential gap with rate 1; 1 - U is in (0, 1]
    if (time > mean) return count;
    ++count;
  }
}

}  // namespace swarmtrack
