#include "bayes_imitation/sim/velocity_script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace bayes_imitation {
namespace sim {

VelocityScript VelocityScript::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw VelocityScriptError(path + ":0: (file): cannot open");
  std::vector<Entry> entries;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;  // blank or comment
    fields.clear();
    fields.str(line);
    const auto fail = [&](const std::string& field, const std::string& message) {
      return VelocityScriptError(path + ":" + std::to_string(number) + ": " + field + ": " + message);
    };
    Entry entry{};
    if (!(fields >> entry.time_s) || !std::isfinite(entry.time_s)) throw fail("time_s", "expected a number");
    if (!(fields >> entry.twist.trans_mm_s) || !std::isfinite(entry.twist.trans_mm_s)) {
      throw fail("trans_mm_s", "expected a number");
    }
    if (!(fields >> entry.twist.rot_deg_s) || !std::isfinite(entry.twist.rot_deg_s)) {
      throw fail("rot_deg_s", "expected a number");
    }
    std::string extra;
    if (fields >> extra) throw fail("(line)", "unexpected '" + extra + "' after three numbers");
    if (entry.time_s < 0) throw fail("time_s", "must not be negative");
    if (!entries.empty() && entry.time_s <= entries.back().time_s) {
      throw fail("time_s", "times must increase");
    }
    entries.push_back(entry);
  }
  if (entries.empty()) throw VelocityScriptError(path + ":" + std::to_string(number) + ": (file): no entries");
  return VelocityScript(std::move(entries));
}

Twist2D VelocityScript::At(double time_s) const {
  // Last entry whose time is <= time_s.
  const auto after = std::upper_bound(entries_.begin(), entries_.end(), time_s,
                                      [](double t, const Entry& e) { return t < e.time_s; });
  if (after == entries_.begin()) return Twist2D();
  return std::prev(after)->twist;
}

}  // namespace sim
}  // namespace bayes_imitation
