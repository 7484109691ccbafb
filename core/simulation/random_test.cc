#include "core/simulation/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmtrack {
namespace {

TEST(Random, EngineIsTheStandardMt19937_64) {
  // The C++ standard fixes this value ([rand.predef]): every library agrees.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(Random, SameSeedSameSequenceDifferentSeedDifferent) {
  Random a(7), b(7), c(8);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    differ += x != c.Normal();
  }
  EXPECT_GT(differ, 95);
  EXPECT_NE(StreamSeed(1, 2, 3), StreamSeed(1, 2, 4));
  EXPECT_NE(StreamSeed(1, 2, 3), StreamSeed(1, 3, 3));
  EXPECT_NE(StreamSeed(1, 2, 3), StreamSeed(2, 2, 3));
}

TEST(Random, UniformMomentsAndRange) {
  Random random(11);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = random.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 0.003);
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0 / 12.0, 0.001);
  for (int i = 0; i < 1000; ++i) {
    const double v = random.Uniform(-1, 1);
    ASSERT_GE(v, -1.0);
    ASSERT_LT(v, 1.0);
  }
}

TEST(Random, NormalMoments) {
  Random random(12);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond_two = 0;
  for (int i = 0; i < n; ++i) {
    const double x = random.Normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond_two += std::abs(x) > 2;
  }
  EXPECT_NEAR(sum / n, 0, 0.01);
  EXPECT_NEAR(sum2 / n, 1, 0.015);
  EXPECT_NEAR(sum4 / n, 3, 0.1);  // Gaussian kurtosis
  EXPECT_NEAR(static_cast<double>(beyond_two) / n, 0.0455, 0.002);
  Random scaled(12);
  EXPECT_DOUBLE_EQ(Random(12).Normal() * 3 + 5, scaled.Normal(5, 3));
}

TEST(Random, UniformIndexCoversAllValuesEvenly) {
  Random random(13);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const uint64_t k = random.UniformIndex(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int count : counts) EXPECT_NEAR(count, 10000, 400);
}

TEST(Random, PoissonMeanAndVariance) {
  for (double mean : {0.0, 0.5, 5.0, 300.0}) {
    Random random(14);
    const int n = 20000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      const double k = static_cast<double>(random.Poisson(mean));
      sum += k;
      sum2 += k * k;
    }
    const double m = sum / n;
    EXPECT_NEAR(m, mean, 0.03 * mean + 0.01) << mean;
    EXPECT_NEAR(sum2 / n - m * m, mean, 0.05 * mean + 0.01) << mean;
  }
}

}  // namespace
}  // namespace swarmtrack
