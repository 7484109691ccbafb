#pragma once

#include <cstdint>
#include <random>

namespace swarmtrack {

// Mixes a 64-bit value (SplitMix64 finalizer); used to derive independent
// seeds for the streams of one scenario.
uint64_t MixSeed(uint64_t value);

// Seed of an independent stream, e.g. (scenario seed, "left noise", frame).
uint64_t StreamSeed(uint64_t seed, uint64_t stream, uint64_t index = 0);

// Random numbers that are identical with every standard library: the
// mt19937_64 engine is fully specified by the C++ standard, while
// std::uniform_real_distribution, std::normal_distribution and std::shuffle
// are not, so the transforms here are our own.
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}

  // Uniform on [0, 1), with 53 random bits.
  double Uniform();
  // Uniform on [low, high).
  double Uniform(double low, double high) { return low + (high - low) * Uniform(); }
  // Uniform integer in [0, count); count > 0. Unbiased (rejection).
  uint64_t UniformIndex(uint64_t count);
  // Standard normal (Marsaglia's polar method: needs only log and sqrt).
  double Normal();
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }
  // Poisson count with the given mean >= 0, by summing exponential gaps,
  // which never underflows for large means (cost grows with the mean).
  int64_t Poisson(double mean);

 private:
  std::mt19937_64 engine_;
  double spare_normal_ = 0;
  bool has_spare_normal_ = false;
};

}  // namespace swarmtrack
