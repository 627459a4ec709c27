// Dam break of Lobovsky et al. (2014), H = 0.3 m (cases/lobovsky_dam_break.toml at l0 = 10 mm), with
// both pressure schemes: the pressure on the downstream wall at z = 15 mm against the experiment's
// 2.5 %, median and 97.5 % over about 100 repetitions. The property checked is the one the
// incompressible scheme is for (paper Section 5.1): the same impact with far less pressure noise.
#include <gtest/gtest.h>

#include <cmath>

#include "built_schemes.hpp"
#include "observers/diagnostics.hpp"
#include "observers/point_average.hpp"
#include "case_runner.hpp"
#include "reference_data.hpp"

namespace {

constexpr double H = 0.3, g = 9.81, rho0 = 1000.0, sensor_x = 1.61, sensor_z = 0.015;
constexpr double window_begin = 2.3, window_end = 6.5;  // t sqrt(g/H): the impact and what follows

// The horizontal momentum balance of the water between a section upstream of the wall and the wall,
// every 10 ms: the force on the wall F (the pressure integrated up the wall), the momentum flux
// through the section, int (rho u^2 + p) dz, and the x-momentum held between them, sum m u.
constexpr double section_x = 1.35, balance_dz = 0.005;
struct MomentumBalance {
  std::vector<double> t, force, flux, held;  // t sqrt(g/H); N/m; N/m; N s/m
};

struct Series {
  std::vector<double> t, p;  // t sqrt(g/H), p / (rho g H)
  MomentumBalance balance;
};

// Kernel averages (Shepard-normalised) at a point: pressure and streamwise velocity; fill sum V W.
struct PointAverage {
  double fill = 0.0, p = 0.0, u = 0.0;
};
PointAverage average_at(const gs::SimState& st, double x, double z) {
  const auto sp = gs::point_sums(st, x, z, [&](std::uint32_t b) { return st.particles.p[b]; });
  const auto su = gs::point_sums(st, x, z, [&](std::uint32_t b) { return st.particles.u[b]; });
  if (!(sp.volume > 0.0)) return {};
  return {sp.volume, sp.value / sp.volume, su.value / su.volume};
}

void record_balance(const gs::SimState& st, MomentumBalance& b) {
  double force = 0.0, flux = 0.0, held = 0.0;
  for (double z = 0.5 * balance_dz; z < 2 * H; z += balance_dz) {
    force += average_at(st, sensor_x, z).p * balance_dz;
    const PointAverage a = average_at(st, section_x, z);
    if (a.fill > 0.5) flux += (rho0 * a.u * a.u + a.p) * balance_dz;
  }
  const auto& ps = st.particles;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == gs::Kind::Fluid && ps.x[i] > section_x) held += ps.m[i] * ps.u[i];
  b.t.push_back(st.time * std::sqrt(g / H));
  b.force.push_back(force);
  b.flux.push_back(flux);
  b.held.push_back(held);
}

Series run(const std::string& scheme) {
  Series s;
  gs::testing::run_case("lobovsky_dam_break.toml",
                        {"numerics.scheme=\"" + scheme + "\"", "numerics.particle_spacing=0.01",
                         "numerics.end_time=1.2", "output.diagnostics_interval=0.001"},
                        [&](const gs::SimState& st) {
                          s.t.push_back(st.time * std::sqrt(g / H));
                          s.p.push_back(gs::probe_pressure(st, sensor_x, sensor_z) / (rho0 * g * H));
                          if (s.t.size() % 10 == 1 && s.t.back() > 2.8 && s.t.back() < 5.8)
                            record_balance(st, s.balance);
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

// Over t sqrt(g/H) = 3 to 5.5 (from after the first peak until the jet falls back): the mean wall force
// against the mean momentum flux less the rate of change of the momentum held, relative; and the RMS
// of the 10 ms imbalances over the same mean.
struct Imbalance {
  double mean = 0.0, rms = 0.0;
};
Imbalance imbalance(const MomentumBalance& b, const char* scheme) {
  double force = 0.0, expected = 0.0, sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 1; i + 1 < b.t.size(); ++i) {
    if (b.t[i] < 3.0 || b.t[i] > 5.5) continue;
    const double rate = (b.held[i + 1] - b.held[i - 1]) / ((b.t[i + 1] - b.t[i - 1]) / std::sqrt(g / H));
    const double e = b.flux[i] - rate;
    force += b.force[i];
    expected += e;
    sum2 += (b.force[i] - e) * (b.force[i] - e);
    ++n;
  }
  EXPECT_GT(n, 30);
  const Imbalance r{force / expected - 1.0, std::sqrt(sum2 / n) / (expected / n)};
  std::printf(
      "%s: wall force %.0f N/m against momentum flux less its accumulation %.0f N/m (%+.1f %%), RMS of the "
      "10 ms imbalances %.0f %% (t sqrt(g/H) 3 to 5.5, section x = %.2f m)\n",
      scheme, force / n, expected / n, 100.0 * r.mean, 100.0 * r.rms, section_x);
  return r;
}

struct Comparison {
  double noise = 0.0, arrival = 0.0, inside = 0.0, mean_excess = 0.0;
  Imbalance balance;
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
  c.balance = imbalance(s.balance, scheme);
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
TEST(VerificationLobovsky, IncompressiblePressureIsFarLessNoisy) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  EXPECT_LT(isph().noise, 0.5 * wcsph().noise);
}

// The surge reaches the sensor within 0.1 of the experiment in t sqrt(g/H) (about 17 ms).
TEST(VerificationLobovsky, WcsphImpactArrivesWithTheExperiments) { EXPECT_LT(std::abs(wcsph().arrival), 0.1); }

TEST(VerificationLobovsky, IsphImpactArrivesWithTheExperiments) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  EXPECT_LT(std::abs(isph().arrival), 0.1);
}

// The plateau after the impact, where the incompressible pressure stays 0.2 to 0.3 rho g H above the
// experiment's median (docs/verification.md), is the pressure that the flow arriving needs: the force
// on the wall balances the momentum flux through x = 1.35 m less the momentum accumulating between.
// Measured at l0 = 10 mm: ISPH within a few per cent, WCSPH's noisy wall pressure far off at times.
TEST(VerificationLobovsky, WallForceBalancesTheMomentumArriving) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  EXPECT_LT(std::abs(isph().balance.mean), 0.10);
  EXPECT_LT(isph().balance.rms, wcsph().balance.rms);
}
