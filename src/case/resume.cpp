#include "case/resume.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "case/case_schema.hpp"
#include "io/checkpoint.hpp"
#include "particles/particle_set.hpp"

namespace gs {

namespace fs = std::filesystem;

const std::vector<std::string>& resumable_keys() {
  static const std::vector<std::string> keys{"numerics.end_time", "output.checkpoint_interval"};
  return keys;
}

namespace {

bool resumable(const std::string& key) {
  return std::find(resumable_keys().begin(), resumable_keys().end(), key) != resumable_keys().end();
}

std::string resumable_list() { return fmt::format("{}", fmt::join(resumable_keys(), " and ")); }

// Every parameter of a resolved case as "section.key" -> its value in TOML syntax.
std::map<std::string, std::string> flattened(const std::string& resolved_toml) {
  std::map<std::string, std::string> values;
  const toml::table root = toml::parse(resolved_toml);
  for (const auto& [section, table] : root) {
    if (!table.is_table()) continue;
    for (const auto& [key, value] : *table.as_table()) {
      std::ostringstream text;
      value.visit([&text](const auto& v) { text << v; });
      values[std::string(section.str()) + "." + std::string(key.str())] = text.str();
    }
  }
  return values;
}

}  // namespace

config::CaseFile resumed_case(const fs::path& dir, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    std::string key = o.substr(0, o.find('='));
    key.erase(key.find_last_not_of(" \t") + 1);
    key.erase(0, key.find_first_not_of(" \t"));
    if (!resumable(key))
      throw std::invalid_argument(fmt::format(
          "--resume: --set {} would change the run it continues; only {} may be set", key, resumable_list()));
  }
  if (!fs::exists(dir / "resolved.toml"))
    throw std::invalid_argument(fmt::format("{} holds no resolved.toml: it is not a run folder", dir.string()));
  return config::CaseFile::load(dir / "resolved.toml", case_schema(), overrides);
}

std::vector<std::string> case_differences(const std::string& recorded, const config::CaseFile& c) {
  std::map<std::string, std::string> then;
  try {
    then = flattened(config::CaseFile::parse(recorded, "the checkpoint's case", case_schema()).resolved_toml());
  } catch (const std::exception& e) {
    return {fmt::format("the checkpoint's case is not one this program reads ({})", e.what())};
  }
  const std::map<std::string, std::string> now = flattened(c.resolved_toml());
  std::vector<std::string> differences;
  auto value = [](const std::map<std::string, std::string>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? std::string("(not set)") : it->second;
  };
  std::map<std::string, bool> keys;
  for (const auto& [key, v] : then) keys[key] = true;
  for (const auto& [key, v] : now) keys[key] = true;
  for (const auto& [key, unused] : keys) {
    if (resumable(key) || value(then, key) == value(now, key)) continue;
    differences.push_back(
        fmt::format("{} = {} in the checkpoint, {} in resolved.toml", key, value(then, key), value(now, key)));
  }
  return differences;
}

void check_checkpoint_state(const fs::path& checkpoint) {
  const io::CheckpointReader state = io::CheckpointReader(checkpoint).section("state");
  const io::CheckpointReader particles = state.section("particles");
  const std::string file = checkpoint.string();
  const double time = state.real("time");
  if (!std::isfinite(time) || time < 0.0)
    throw std::runtime_error(fmt::format("{}: the state's time {} is not a time a run reaches", file, time));
  const std::vector<std::uint8_t> kind = particles.bytes("kind");
  if (kind.empty()) throw std::runtime_error(fmt::format("{}: the state holds no particles", file));
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] > static_cast<std::uint8_t>(Kind::Inflow))
      throw std::runtime_error(fmt::format("{}: particle {} is of kind {}, not one a run holds", file, i, kind[i]));
  // Each array with what its values may be, besides finite.
  struct Rule {
    const char* name;
    bool (*allows)(double);
    const char* allowed;
  };
  const auto any = [](double) { return true; };
  const auto positive = [](double v) { return v > 0.0; };
  const Rule rules[] = {{"x", any, "finite"},          {"z", any, "finite"},
                        {"u", any, "finite"},          {"w", any, "finite"},
                        {"p", any, "finite"},          {"rho", positive, "finite and positive"},
                        {"m", positive, "finite and positive"},
                        {"phi", [](double v) { return v > 0.0 && v <= 1.0; }, "in (0, 1]"}};
  for (const Rule& rule : rules) {
    const std::vector<double> values = particles.reals(rule.name);
    if (values.size() != kind.size())
      throw std::runtime_error(fmt::format("{}: particle array '{}' has {} values for {} particles", file, rule.name,
                                           values.size(), kind.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]) || !rule.allows(values[i]))
        throw std::runtime_error(fmt::format("{}: particle {} has {} = {}, where it must be {}", file, i, rule.name,
                                             values[i], rule.allowed));
  }
}

ResumePoint choose_checkpoint(const fs::path& dir, const config::CaseFile& c) {
  ResumePoint point;
  const fs::path newest = dir / "checkpoint.h5";
  for (const fs::path& candidate : {newest, io::previous_checkpoint(newest)}) {
    if (!fs::exists(candidate)) {
      point.passed_over.push_back(fmt::format("{} is missing", candidate.filename().string()));
      continue;
    }
    try {
      io::verify_checkpoint(candidate);
      const io::CheckpointReader r(candidate);
      if (!r.has("case")) throw std::runtime_error(fmt::format("{}: it records no case", candidate.string()));
      if (const auto differences = case_differences(r.text("case"), c); !differences.empty())
        throw std::invalid_argument(fmt::format(
            "{} was written for another case than {}: {}; a resume may change only {}", candidate.string(),
            (dir / "resolved.toml").string(), fmt::join(differences, "; "), resumable_list()));
      check_checkpoint_state(candidate);
      point.checkpoint = candidate;
      return point;
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      point.passed_over.push_back(e.what());
    }
  }
  if (!fs::exists(newest) && !fs::exists(io::previous_checkpoint(newest)))
    throw std::invalid_argument(
        fmt::format("{} holds no checkpoint.h5: the run stopped before its first checkpoint, or ran with "
                    "output.checkpoint_interval = 0",
                    dir.string()));
  throw std::invalid_argument(fmt::format("no checkpoint of {} can be resumed from: {}", dir.string(),
                                          fmt::join(point.passed_over, "; ")));
}

}  // namespace gs
