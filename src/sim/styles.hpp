#pragma once
// Styles: how a pressure scheme or a fix is named in a case file, which parameters it adds to the case
// schema, and how it is made from a case (after LAMMPS's FixStyle and PySPH's Scheme.add_user_options).
// Each scheme or fix defines its style in its own folder; src/case/styles.cpp lists them, one line each,
// and the case schema and set-up read only that list.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "config/case_file.hpp"
#include "config/schema.hpp"
#include "geometry/open_channel.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/state.hpp"

namespace gs {

// What a fix's factory reads besides the case file.
struct StyleContext {
  SimState& state;
  // The paper's flume, when the layout is it: the lines where its open boundaries stand.
  const OpenChannelSpec* open_channel_spec = nullptr;
  const OpenChannelGeometry* open_channel = nullptr;
};

struct SchemeStyle {
  std::string_view name;         // its value of numerics.scheme
  std::string_view description;  // one line for the parameter reference
  // Adds the scheme's own parameters to the case schema (its section, and any key of a shared section
  // that applies to it alone).
  void (*add_options)(config::Schema& schema);
  // The scheme a validated case asks for; reference_speed is the layout's (sqrt(2 g H) of a tank, ...).
  std::unique_ptr<PressureScheme> (*make)(const config::CaseFile& c, double reference_speed);
  // Warnings about a combination of the case's options, shown by check and logged by run.
  void (*warn)(const config::CaseFile& c, std::vector<std::string>& warnings) = nullptr;
  // Under mpirun: whether the case's solve is shared between the ranks, this process's rank, and the
  // end of every rank at an error (null: the scheme runs on one process only).
  bool (*shares_ranks)(const config::CaseFile& c) = nullptr;
  int (*rank)() = nullptr;
  void (*abort_ranks)(int code) = nullptr;
};

struct FixStyle {
  std::string_view name;  // the fix's name (Fix::name, the checkpoint's section)
  // Adds the fix's own section to the case schema (null: its parameters are its layout's).
  void (*add_options)(config::Schema& schema) = nullptr;
  // Adds the fix to the state when the case asks for it.
  void (*add)(const config::CaseFile& c, StyleContext& ctx) = nullptr;
};

// The styles this program was built with (src/case/styles.cpp), in the order they are listed.
const std::vector<SchemeStyle>& scheme_styles();
const std::vector<FixStyle>& fix_styles();
// The sections of the schemes this build leaves out (GRAVELSPH_WITH_ISPH=OFF: "isph"), which case files
// may hold all the same.
const std::vector<std::string>& absent_scheme_sections();
// The style of numerics.scheme = name (std::invalid_argument for an unknown name).
const SchemeStyle& scheme_style(std::string_view name);

}  // namespace gs
