#include "sim/state_checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <utility>

#include "io/counted.hpp"

namespace gs {

namespace {

// The particle arrays of reals by name (the kinds are bytes, the ids 32-bit counts).
template <class Particles>
auto real_arrays(Particles& ps) {
  using Array = decltype(&ps.x);
  return std::array<std::pair<const char*, Array>, 8>{{{"x", &ps.x},
                                                       {"z", &ps.z},
                                                       {"u", &ps.u},
                                                       {"w", &ps.w},
                                                       {"rho", &ps.rho},
                                                       {"p", &ps.p},
                                                       {"m", &ps.m},
                                                       {"phi", &ps.phi}}};
}

void save_particles(io::CheckpointWriter& w, const ParticleSet& ps) {
  for (const auto& [name, values] : real_arrays(ps)) w.reals(name, *values);
  std::vector<std::uint8_t> kind(ps.kind.size());
  std::transform(ps.kind.begin(), ps.kind.end(), kind.begin(), [](Kind k) { return static_cast<std::uint8_t>(k); });
  w.bytes("kind", kind);
  w.ids("id", ps.id);
  w.count("next_id", ps.next_id);
}

// The count comes from the checkpoint: fixes add and remove particles as a run goes.
void load_particles(const io::CheckpointReader& r, ParticleSet& ps) {
  const std::vector<std::uint8_t> kind = r.bytes("kind");
  for (const auto& [name, values] : real_arrays(ps)) {
    *values = r.reals(name);
    if (values->size() != kind.size())
      throw std::runtime_error(fmt::format("{}: particle array '{}' has {} for {}", r.path().string(), name,
                                           io::counted(values->size(), "value"), io::counted(kind.size(), "particle")));
  }
  ps.kind.resize(kind.size());
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (kind[i] > static_cast<std::uint8_t>(Kind::Inflow))
      throw std::runtime_error(
          fmt::format("{}: particle {} is of kind {}, not one a checkpoint holds", r.path().string(), i, kind[i]));
    ps.kind[i] = static_cast<Kind>(kind[i]);
  }
  ps.id = r.ids("id");
  if (ps.id.size() != kind.size())
    throw std::runtime_error(fmt::format("{}: particle array 'id' has {} for {}", r.path().string(),
                                         io::counted(ps.id.size(), "value"), io::counted(kind.size(), "particle")));
  const std::uint64_t next_id = r.count("next_id");
  if (next_id > std::numeric_limits<std::uint32_t>::max() ||
      std::any_of(ps.id.begin(), ps.id.end(), [&](std::uint32_t id) { return id >= next_id; }))
    throw std::runtime_error(
        fmt::format("{}: the particle ids are not all below next_id = {}", r.path().string(), next_id));
  ps.next_id = static_cast<std::uint32_t>(next_id);
}

}  // namespace

void save_state(io::CheckpointWriter& w, const SimState& state) {
  io::CheckpointWriter particles = w.section("particles"), neighbours = w.section("neighbours"),
                       fixes = w.section("fixes");
  save_particles(particles, state.particles);
  w.real("time", state.time);
  w.count("step", state.step);
  state.neighbours.save(neighbours);
  state.fixes.save(fixes);
}

void load_state(const io::CheckpointReader& r, SimState& state) {
  load_particles(r.section("particles"), state.particles);
  state.time = r.real("time");
  state.step = r.count("step");
  state.neighbours.load(r.section("neighbours"), state.particles, state.domain);
  state.fixes.load(r.section("fixes"));
}

}  // namespace gs
