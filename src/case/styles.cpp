// The styles of this program: one line per pressure scheme and per fix. A new scheme or fix lives in a
// folder of its own and is added here (and, for a new folder, as a library in CMakeLists.txt).
#include "sim/styles.hpp"

#include <stdexcept>

#include "fixes/open_channel_boundary_styles.hpp"
#include "fixes/particle_shifting_style.hpp"
#include "wcsph/wcsph_style.hpp"
#ifdef GRAVELSPH_WITH_ISPH
#include "isph/isph_style.hpp"
#endif

namespace gs {

const std::vector<SchemeStyle>& scheme_styles() {
  static const std::vector<SchemeStyle> styles{
      wcsph::style(),
#ifdef GRAVELSPH_WITH_ISPH
      isph::style(),
#endif
  };
  return styles;
}

// In the order their hooks run in a step (shifting moves the particles before the inflow sets the
// velocity of its region).
const std::vector<FixStyle>& fix_styles() {
  static const std::vector<FixStyle> styles{particle_shifting_style(), porous_inflow_style(),
                                            imaginary_wall_outflow_style()};
  return styles;
}

const std::vector<std::string>& absent_scheme_sections() {
#ifdef GRAVELSPH_WITH_ISPH
  static const std::vector<std::string> absent;
#else
  static const std::vector<std::string> absent{"isph"};
#endif
  return absent;
}

const SchemeStyle& scheme_style(std::string_view name) {
  for (const SchemeStyle& s : scheme_styles())
    if (s.name == name) return s;
  throw std::invalid_argument("no pressure scheme named " + std::string(name) + " in this build");
}

}  // namespace gs
