// YAML persistence of the estimator's observations (see friction_observation_store.h).
#include "baxter_pivoting/estimator/friction_observation_store.h"
#include "baxter_pivoting/util/format.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace baxter_pivoting {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

/// "{a: 1, b: 2.5}" -> {a: 1, b: 2.5}; throws std::invalid_argument on anything else.
std::map<std::string, double> parseFlowMapping(const std::string& text) {
  const std::string s = trim(text);
  if (s.size() < 2 || s.front() != '{' || s.back() != '}') throw std::invalid_argument("expected {key: value, ...}");
  std::map<std::string, double> out;
  std::stringstream body(s.substr(1, s.size() - 2));
  std::string item;
  while (std::getline(body, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos) throw std::invalid_argument("expected key: value in \"" + trim(item) + "\"");
    const std::string key = trim(item.substr(0, colon));
    const std::string value = trim(item.substr(colon + 1));
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || errno == ERANGE)
      throw std::invalid_argument("\"" + value + "\" is not a number (key " + key + ")");
    out[key] = v;
  }
  return out;
}

double field(const std::map<std::string, double>& m, const std::string& key) {
  const auto it = m.find(key);
  if (it == m.end()) throw std::invalid_argument("missing key " + key);
  return it->second;
}

}  // namespace

void saveFrictionObservations(const std::string& path, const StoredFriction& data) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw ObservationStoreError("cannot write " + tmp + ": " + std::strerror(errno));
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "# friction_estimator observations (baxter_pivoting): the prior of the last reset and every\n"
           "# accepted observation. Rewritten after every change; delete it to start afresh.\n";
    out << "prior: {mu: " << data.prior_mu << ", xi: " << data.prior_xi << "}\n";
    out << "observations:" << (data.observations.empty() ? " []" : "") << "\n";
    for (const auto& o : data.observations) {
      out << "  - {start_angle: " << o.start_angle << ", initial_velocity: " << o.initial_velocity
          << ", finger_distance: " << o.finger_distance << ", gravity: " << o.gravity.g_p
          << ", gravity_direction: " << o.gravity.direction << ", observed_angle: " << o.observed_angle
          << ", weight: " << o.weight << ", stop_deceleration: " << o.stop_deceleration << ", stop_turn_share: " << o.stop_turn_share
          << ", stop_along_share: " << o.stop_along_share << ", ramp_acceleration: " << o.ramp_acceleration
          << ", grip_distance: " << o.grip_distance << ", release_angle: " << o.release_angle
          << ", grasp_radius: " << o.grasp_radius << ", grasp_d0: " << o.grasp_d0 << "}\n";
    }
    out.flush();
    if (!out) throw ObservationStoreError("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw ObservationStoreError("cannot replace " + path + ": " + std::strerror(errno));
}

namespace {
/// One stored observation. The keys added since the first files are optional, each with the
/// value that reproduces how such a file was fitted then.
FrictionObservation observationFrom(const std::map<std::string, double>& m) {
  FrictionObservation o;
  o.start_angle = field(m, "start_angle");
  o.initial_velocity = field(m, "initial_velocity");
  o.finger_distance = field(m, "finger_distance");
  o.gravity.g_p = field(m, "gravity");
  o.gravity.direction = field(m, "gravity_direction");
  o.observed_angle = field(m, "observed_angle");
  o.weight = field(m, "weight");
  const std::pair<const char*, double*> optional[] = {
      // Before the release model: an instantaneous stop. Before the stop's split: the whole stop
      // across the tool. Before stage 1's ramp was modelled: the grip taken to hold. Before the
      // grasp was measured: the configured tool's.
      {"stop_deceleration", &o.stop_deceleration}, {"stop_turn_share", &o.stop_turn_share},
      {"stop_along_share", &o.stop_along_share},   {"ramp_acceleration", &o.ramp_acceleration},
      {"grip_distance", &o.grip_distance},         {"release_angle", &o.release_angle},
      {"grasp_radius", &o.grasp_radius},           {"grasp_d0", &o.grasp_d0}};
  for (const auto& [key, value] : optional)
    if (m.count(key)) *value = field(m, key);
  return o;
}
}  // namespace

StoredFriction loadFrictionObservations(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ObservationStoreError("cannot read " + path + ": " + std::strerror(errno));
  StoredFriction data;
  bool have_prior = false, in_list = false, have_list = false;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = trim(line);
    try {
      if (t.empty() || t[0] == '#') continue;
      if (t.rfind("prior:", 0) == 0) {
        const auto m = parseFlowMapping(t.substr(6));
        data.prior_mu = field(m, "mu");
        data.prior_xi = field(m, "xi");
        have_prior = true;
        in_list = false;
      } else if (t.rfind("observations:", 0) == 0) {
        const std::string rest = trim(t.substr(13));
        if (!rest.empty() && rest != "[]") throw std::invalid_argument("expected a block list after observations:");
        in_list = rest.empty();
        have_list = true;
      } else if (in_list && t.rfind("- ", 0) == 0) {
        const FrictionObservation o = observationFrom(parseFlowMapping(t.substr(2)));
        data.observations.push_back(o);
        data.lines.push_back(number);
      } else {
        throw std::invalid_argument("unexpected line");
      }
    } catch (const std::invalid_argument& e) {
      throw ObservationStoreError(path + ":" + formatNumber(number) + ": " + e.what() + ": \"" + t + "\"");
    }
  }
  if (!have_prior || !have_list) throw ObservationStoreError(path + ": needs both a prior: and an observations: entry");
  return data;
}

void checkStoredObservations(const std::string& path, const StoredFriction& data, const FrictionEstimator& estimator) {
  for (std::size_t i = 0; i < data.observations.size(); ++i) {
    const std::string reason = estimator.problemWith(data.observations[i]);
    if (reason.empty()) continue;
    const std::string where = i < data.lines.size() ? formatNumber(data.lines[i]) : "observation " + formatNumber(i);
    throw ObservationStoreError(path + ":" + where + ": observation refused: " + reason);
  }
}

}  // namespace baxter_pivoting
