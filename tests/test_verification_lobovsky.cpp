// Dam break of Lobovsky et al. (2014), H = 0.3 m (cases/lobovsky_dam_break.toml at l0 = 10 mm), with
// both pressure schemes: the pressure on the downstream wall at z = 15 mm against the experiment's
// 2.5 %, median and 97.5 % over about 100 repetitions. The property checked is the one the
// incompressible scheme is for (paper Section 5.1): the same impact with far less pressure noise.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/diagnostics.hpp"
#include "case_runner.hpp"
#include "reference_data.hpp"

namespace {

constexpr double H = 0.3, g = 9.81, rho0 = 1000.0, sensor_x = 1.61, sensor_z = 0.015;
constexpr double window_begin = 2.3, window_end = 6.5;  // t sqrt(g/H): the impact and what follows

struct Series {
  std::vector<double> t, p;  // t sqrt(g/H), p / (rho g H)
};

Series run(const std::string& scheme) {
  Series s;
  gs::testing::run_case("lobovsky_dam_break.toml",
                        {"numerics.scheme=\"" + scheme + "\"", "numerics.particle_spacing=0.01",
                         "numerics.end_time=1.2", "output.diagnostics_interval=0.001"},
                        [&](const gs::SimState& st) {
                          s.t.push_back(st.time * std::sqrt(g / H));
                          s.p.push_back(gs::probe_pressure(st, sensor_x, sensor_z) / (rho0 * g * H));
                        });
  return s;
}

// RMS of p less its running mean over 0.2 in t sqrt(g/H), over the window: the noise.
double noise(const Series& s) {
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < window_begin || s.t[i] > window_end) continue;
    double mean = 0.0;
    int m = 0;
    for (std::size_t j = 0; j < s.t.size(); ++j)
      if (std::abs(s.t[j] - s.t[i]) <= 0.1) {
        mean += s.p[j];
        ++m;
      }
    mean /= m;
    sum2 += (s.p[i] - mean) * (s.p[i] - mean);
    ++n;
  }
  return std::sqrt(sum2 / n);
}

// First time the pressure exceeds half of rho g H.
double arrival(const std::vector<double>& t, const std::vector<double>& p) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (p[i] > 0.5) return t[i];
  return 1e9;
}

struct Comparison {
  double noise = 0.0, arrival = 0.0, inside = 0.0, mean_excess = 0.0;
};

Comparison compare(const Series& s, const char* scheme) {
  const auto ref = gs::testing::read_reference("lobovsky_2014_H300_sensor2_z15mm_percentiles_aquagpusph.csv");
  const auto &tr = ref[0], &lo = ref[1], &median = ref[2], &hi = ref[3];
  Comparison c;
  c.noise = noise(s);
  c.arrival = arrival(s.t, s.p) - arrival(tr, median);
  int n = 0, in = 0;
  double excess = 0.0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (tr[k] < window_begin || tr[k] > window_end) continue;
    const double p = gs::testing::interpolate(s.t, s.p, tr[k]);
    in += p >= lo[k] && p <= hi[k];
    excess += p - median[k];
    ++n;
  }
  c.inside = static_cast<double>(in) / n;
  c.mean_excess = excess / n;
  std::printf(
      "%s: noise %.3f rho g H, arrival %+.3f after the experiment's, %.0f %% of the samples inside the "
      "2.5-97.5 %% band, mean %+.3f rho g H above the median (t sqrt(g/H) %.1f to %.1f)\n",
      scheme, c.noise, c.arrival, 100.0 * c.inside, c.mean_excess, window_begin, window_end);
  return c;
}

const Comparison& isph() {
  static const Comparison c = compare(run("isph"), "isph");
  return c;
}
const Comparison& wcsph() {
  static const Comparison c = compare(run("wcsph"), "wcsph");
  return c;
}

}  // namespace

// Measured at l0 = 10 mm: 0.27 against 1.29 (a fifth).
TEST(VerificationLobovsky, IncompressiblePressureIsFarLessNoisy) { EXPECT_LT(isph().noise, 0.5 * wcsph().noise); }

// The surge reaches the sensor within 0.1 of the experiment in t sqrt(g/H) (about 17 ms).
TEST(VerificationLobovsky, ImpactArrivesWithTheExperiments) {
  EXPECT_LT(std::abs(isph().arrival), 0.1);
  EXPECT_LT(std::abs(wcsph().arrival), 0.1);
}
