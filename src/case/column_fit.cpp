#include "case/column_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "case/bed_setup.hpp"
#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "column/column_model.hpp"

namespace gs {

namespace {

constexpr double discharge_tolerance = 1e-9;  // relative, of the bisection
constexpr int scale_steps = 10;               // the search spans the case's value times 2^-10 to 2^10

std::string real_literal(double v) { return fmt::format("{:.17g}", v); }

// The numeric [bed] and [turbulence] keys that apply to the case.
std::vector<std::string> fit_keys(const config::CaseFile& c) {
  std::vector<std::string> keys;
  for (const auto& p : case_schema().params())
    if (p.type == config::Type::Real && (p.section() == "bed" || p.section() == "turbulence") && c.applies(p.key))
      keys.push_back(p.key);
  return keys;
}

// The samples of the range: its finite ends (nudged inside when open) and plus or minus the case's value
// times powers of two, those within it.
std::vector<double> samples(const config::Range& r, double value) {
  const double scale = value != 0.0 ? std::abs(value) : 1.0;
  std::vector<double> v;
  if (r.min) v.push_back(r.min_inclusive ? *r.min : *r.min + 1e-9 * std::max(scale, std::abs(*r.min)));
  if (r.max) v.push_back(r.max_inclusive ? *r.max : *r.max - 1e-9 * std::max(scale, std::abs(*r.max)));
  for (int k = -scale_steps; k <= scale_steps; ++k)
    for (const double sign : {-1.0, 1.0}) v.push_back(sign * scale * std::ldexp(1.0, k));
  v.erase(std::remove_if(v.begin(), v.end(), [&](double x) { return !config::in_range(r, x); }), v.end());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

ColumnFitResult fit_column_parameter(const std::string& file, const std::vector<std::string>& overrides,
                                     const std::string& key, double discharge) {
  const auto c = config::CaseFile::load(file, case_schema(), overrides);
  const auto keys = fit_keys(c);
  if (std::find(keys.begin(), keys.end(), key) == keys.end())
    throw std::invalid_argument(fmt::format("--fit {}: not a numeric [bed] or [turbulence] parameter of {}; one of {}",
                                            key, file, config::quoted_list(keys)));
  ColumnFitResult fit;
  fit.key = key;
  if (discharge > 0.0)
    fit.target = discharge;
  else if (c.applies("flow.discharge"))
    fit.target = case_unit_discharge(c);
  else
    throw std::invalid_argument(
        fmt::format("--fit {}: {} gives no discharge (flow.discharge): give the target with --discharge", key, file));
  const config::ParamSpec& spec = *case_schema().find(key);
  // The column's discharge with `key` set to v; none where the closure refuses the value.
  auto carried = [&](double v) -> std::optional<double> {
    try {
      const auto cv = config::CaseFile::parse(c.resolved_toml(), file, case_schema(), {key + "=" + real_literal(v)});
      const BedClosures bed = bed_closures(cv);
      ++fit.solves;
      const ColumnProfile p = solve_column(column_input(cv, bed));
      if (!p.converged || !std::isfinite(p.discharge)) return std::nullopt;
      return p.discharge;
    } catch (const config::CaseError&) {
      return std::nullopt;  // a value the closure refuses (a bed level that leaves its layer)
    } catch (const std::runtime_error&) {
      return std::nullopt;  // the column did not converge
    }
  };
  const std::vector<double> x = samples(spec.range, c.real(key));
  std::vector<std::pair<double, double>> found;  // (value, discharge) where the column solved
  for (double v : x)
    if (const auto q = carried(v)) found.emplace_back(v, *q);
  for (std::size_t k = 1; k < found.size(); ++k) {
    double lo = found[k - 1].first, hi = found[k].first;
    double f_lo = found[k - 1].second - fit.target;
    if (f_lo == 0.0) {
      fit.value = lo, fit.discharge = found[k - 1].second;
      return fit;
    }
    if ((found[k].second - fit.target) * f_lo > 0.0) continue;
    fit.value = hi, fit.discharge = found[k].second;
    for (int it = 0; it < 200 && std::abs(fit.discharge - fit.target) > discharge_tolerance * fit.target; ++it) {
      const double mid = 0.5 * (lo + hi);
      const auto q = carried(mid);
      if (!q) break;
      fit.value = mid, fit.discharge = *q;
      if ((*q - fit.target) * f_lo > 0.0)
        lo = mid, f_lo = *q - fit.target;
      else
        hi = mid;
    }
    return fit;
  }
  const std::string range = config::describe(spec.range).empty() ? "any value" : config::describe(spec.range);
  std::string carries = "the column model solved at none of them";
  if (!found.empty()) {
    const auto [lo, hi] = std::minmax_element(found.begin(), found.end(),
                                              [](const auto& a, const auto& b) { return a.second < b.second; });
    carries = fmt::format("the column model carries q = {:.5g} to {:.5g} m^2/s there", lo->second, hi->second);
  }
  throw std::invalid_argument(fmt::format(
      "--fit {}: no value in its allowed range ({}) makes the column model carry q = {:.5g} m^2/s at z_ws = {:g} m: "
      "searched {:.4g} to {:.4g}{}, and {}",
      key, range, fit.target, c.real("flow.water_surface"), x.empty() ? 0.0 : x.front(), x.empty() ? 0.0 : x.back(),
      spec.unit == "-" ? std::string() : " " + spec.unit, carries));
}

}  // namespace gs
