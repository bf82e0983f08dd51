// The attempt log's CSV form and its appending to a file.
#include "baxter_pivoting/execution/attempt_log.h"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace baxter_pivoting {

std::string AttemptLog::csvHeader() {
  return "goal,attempt,target_angle,tolerance,start_angle,initial_velocity,finger_distance,gravity,predicted_angle,"
         "observed_angle,mu,xi,reached";
}

std::string AttemptLog::csvLines() const {
  std::ostringstream os;
  os << std::setprecision(10);
  for (const auto& e : entries_) {
    os << label_ << ',' << e.attempt << ',' << e.target_angle << ',' << e.tolerance << ',' << e.start_angle << ',' << e.initial_velocity
       << ',' << e.finger_distance << ',' << e.gravity << ',' << e.predicted_angle << ',' << e.observed_angle << ','
       << e.mu << ',' << e.xi << ',' << (e.reached ? 1 : 0) << '\n';
  }
  return os.str();
}

bool AttemptLog::appendCsv(const std::string& path, std::string* error) const {
  bool needs_header = true;
  {
    std::ifstream in(path);
    if (in.good() && in.peek() != std::ifstream::traits_type::eof()) needs_header = false;
  }
  std::ofstream out(path, std::ios::app);
  if (!out) {
    if (error) *error = "cannot open " + path + " for appending";
    return false;
  }
  if (needs_header) out << csvHeader() << '\n';
  out << csvLines();
  out.flush();
  if (!out) {
    if (error) *error = "writing " + path + " failed";
    return false;
  }
  return true;
}

}  // namespace baxter_pivoting
