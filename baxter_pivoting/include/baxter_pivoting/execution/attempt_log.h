// The attempts of one goal, without ROS: for the action's result, the CSV and the plots.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace baxter_pivoting {

/// One attempt, for the action's result, the CSV and the plots.
struct AttemptEntry {
  unsigned attempt = 0;
  double target_angle = 0.0;
  double tolerance = 0.0;
  double start_angle = 0.0;
  double initial_velocity = 0.0;  ///< rad/s commanded
  double finger_distance = 0.0;   ///< m commanded
  double gravity = 0.0;           ///< m/s^2, in-plane g_p
  double predicted_angle = 0.0;
  double observed_angle = 0.0;
  double mu = 0.0;  ///< estimate after this attempt's update
  double xi = 0.0;
  bool reached = false;
};

/// The attempts of one goal, and their CSV form (one header, one line per attempt; the goal's
/// label in the first column so several goals can share a file).
class AttemptLog {
 public:
  explicit AttemptLog(std::string goal_label) : label_(std::move(goal_label)) {}
  void add(const AttemptEntry& entry) { entries_.push_back(entry); }
  const std::vector<AttemptEntry>& entries() const { return entries_; }
  const std::string& label() const { return label_; }

  static std::string csvHeader();
  std::string csvLines() const;
  /// Appends the lines to `path`, writing the header first when the file is new or empty.
  /// Returns false (and leaves `error`) when the file cannot be written.
  bool appendCsv(const std::string& path, std::string* error) const;

 private:
  std::string label_;
  std::vector<AttemptEntry> entries_;
};

}  // namespace baxter_pivoting
