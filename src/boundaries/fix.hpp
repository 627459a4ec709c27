#pragma once
// Boundaries and forcings as small named "fixes" with one life cycle (after LAMMPS's fixes). Both
// pressure schemes call the hooks at the same places of a step, and a fix knows nothing of the
// scheme:
//   setup(state)                  once, before the first step;
//   before_neighbour_build(state) just before the neighbour list is rebuilt: the only moment a fix may
//                                 add particles or mark them Kind::Removed (the build drops those);
//   after_force(state, ax, az)    after the scheme's pair forces, before it integrates: a fix adds
//                                 accelerations of fluid particles;
//   end_of_step(state)            after the particles moved and the time advanced.
// A fix with state of its own (counters, a controller) saves it in checkpoints and loads it back
// after set-up has built the fix afresh.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/checkpoint.hpp"

namespace gs {

struct SimState;

class Fix {
 public:
  virtual ~Fix() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  virtual void setup(SimState& state) { (void)state; }
  virtual void before_neighbour_build(SimState& state) { (void)state; }
  virtual void after_force(const SimState& state, double* ax, double* az) {
    (void)state;
    (void)ax;
    (void)az;
  }
  virtual void end_of_step(SimState& state) { (void)state; }
  virtual void save(io::CheckpointWriter& w) const { (void)w; }
  virtual void load(const io::CheckpointReader& r) { (void)r; }
};

// The fixes of a state, called in the order they were added.
class Fixes {
 public:
  void add(std::unique_ptr<Fix> fix) { fixes_.push_back(std::move(fix)); }
  [[nodiscard]] bool empty() const { return fixes_.empty(); }
  void setup(SimState& state) {
    for (auto& f : fixes_) f->setup(state);
  }
  void before_neighbour_build(SimState& state) {
    for (auto& f : fixes_) f->before_neighbour_build(state);
  }
  void after_force(const SimState& state, double* ax, double* az) {
    for (auto& f : fixes_) f->after_force(state, ax, az);
  }
  void end_of_step(SimState& state) {
    for (auto& f : fixes_) f->end_of_step(state);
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
  // The first fix of type T, or nullptr.
  template <class T>
  [[nodiscard]] T* find() const {
    for (const auto& f : fixes_)
      if (auto* t = dynamic_cast<T*>(f.get())) return t;
    return nullptr;
  }

 private:
  [[nodiscard]] std::string section_name(std::size_t k) const {
    return std::to_string(k) + "_" + std::string(fixes_[k]->name());
  }
  std::vector<std::unique_ptr<Fix>> fixes_;
};

}  // namespace gs
