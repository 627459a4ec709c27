#pragma once
// Boundaries and forcings as small named "fixes" with one life cycle (after LAMMPS's fixes). The step
// driver (sim/step_driver.hpp) calls the hooks at the same places of every scheme's step, and a fix
// knows nothing of the scheme:
//   setup(state)                  once, before the first step;
//   before_neighbour_build(state) just before the neighbour list is rebuilt: the only moment a fix may
//                                 add particles or mark them Kind::Removed (the build drops those);
//   open_boundaries(state, out)   at the start of a step: the open boundaries the fix maintains, as
//                                 descriptions the scheme imposes its own way (boundaries/open_boundary.hpp);
//   after_force(state, ax, az)    after each of the scheme's force evaluations, before it integrates: a
//                                 fix adds accelerations of fluid particles;
//   end_of_step(state)            after the particles moved and the time advanced.
// Between steps a fix tells what crossed its boundary (flux, for the run's mass balance) and reports
// an event once in the run's log (note).
// A fix with state of its own (counters, a controller) saves it in checkpoints and loads it back
// after set-up has built the fix afresh.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "boundaries/open_boundary.hpp"
#include "io/checkpoint.hpp"

namespace gs {

struct SimState;

// What has crossed the open boundaries so far: the particles and mass let in, let out downstream, and
// lost back upstream through an inlet.
struct BoundaryFlux {
  std::size_t particles_in = 0, particles_out = 0, particles_back = 0;
  double mass_in = 0.0, mass_out = 0.0, mass_back = 0.0;  // kg per unit width
};

class Fix {
 public:
  virtual ~Fix() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  virtual void setup(SimState& state) { (void)state; }
  virtual void before_neighbour_build(SimState& state) { (void)state; }
  virtual void open_boundaries(const SimState& state, std::vector<OpenBoundary>& out) const {
    (void)state;
    (void)out;
  }
  virtual void after_force(const SimState& state, double* ax, double* az) {
    (void)state;
    (void)ax;
    (void)az;
  }
  virtual void end_of_step(SimState& state) { (void)state; }
  virtual void flux(BoundaryFlux& sum) const { (void)sum; }
  // Text for the log when something happened since the last call (empty otherwise).
  virtual std::string note(const SimState& state) {
    (void)state;
    return {};
  }
  virtual void save(io::CheckpointWriter& w) const { (void)w; }
  virtual void load(const io::CheckpointReader& r) { (void)r; }
};

// The fixes of a state, called in the order they were added.
class Fixes {
 public:
  // Adds a fix; the reference stays valid while the state lives (for the observers that read it).
  template <class T>
  T& add(std::unique_ptr<T> fix) {
    T& added = *fix;
    fixes_.push_back(std::move(fix));
    return added;
  }
  [[nodiscard]] bool empty() const { return fixes_.empty(); }
  void setup(SimState& state) {
    for (auto& f : fixes_) f->setup(state);
  }
  void before_neighbour_build(SimState& state) {
    for (auto& f : fixes_) f->before_neighbour_build(state);
  }
  // Every fix's open boundaries, in place of what `out` held.
  void open_boundaries(const SimState& state, std::vector<OpenBoundary>& out) const {
    out.clear();
    for (const auto& f : fixes_) f->open_boundaries(state, out);
  }
  void after_force(const SimState& state, double* ax, double* az) {
    for (auto& f : fixes_) f->after_force(state, ax, az);
  }
  void end_of_step(SimState& state) {
    for (auto& f : fixes_) f->end_of_step(state);
  }
  [[nodiscard]] BoundaryFlux flux() const {
    BoundaryFlux sum;
    for (const auto& f : fixes_) f->flux(sum);
    return sum;
  }
  // Each fix's note, one per line (empty when none has one).
  std::string notes(const SimState& state) {
    std::string text;
    for (auto& f : fixes_)
      if (std::string n = f->note(state); !n.empty()) text += (text.empty() ? "" : "\n") + n;
    return text;
  }
  // Each fix in a section named by its position and name, so that no fix reads another's data.
  void save(io::CheckpointWriter& w) const {
    for (std::size_t k = 0; k < fixes_.size(); ++k) {
      io::CheckpointWriter section = w.section(section_name(k));
      fixes_[k]->save(section);
    }
  }
  void load(const io::CheckpointReader& r) {
    for (std::size_t k = 0; k < fixes_.size(); ++k) fixes_[k]->load(r.section(section_name(k)));
  }

 private:
  [[nodiscard]] std::string section_name(std::size_t k) const {
    return std::to_string(k) + "_" + std::string(fixes_[k]->name());
  }
  std::vector<std::unique_ptr<Fix>> fixes_;
};

}  // namespace gs
