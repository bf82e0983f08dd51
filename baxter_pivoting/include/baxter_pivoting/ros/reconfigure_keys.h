// A node's dynamic_reconfigure callback against its generated Config (ROS side only): the cfg's
// parameters come from config/schema.yaml (`reconfigure: true`), so a key marked there that the
// node's callback does not apply would be offered, set and silently ignored. The node checks at
// start-up that the Config holds exactly the keys it applies, and refuses to start otherwise.
#pragma once

#include <set>
#include <string>

#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

/// Throws ParameterError (the node exits naming it) naming `cfg` and both lists unless Config's
/// parameters are `applied`.
template <typename Config>
void requireReconfigureKeys(const std::set<std::string>& applied, const std::string& cfg) {
  std::set<std::string> offered;
  for (const auto& d : Config::__getParamDescriptions__()) offered.insert(d->name);
  if (offered == applied) return;
  auto list = [](const std::set<std::string>& keys) {
    std::string out;
    for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
    return out;
  };
  throw ParameterError(cfg + " offers {" + list(offered) + "} but the node applies {" + list(applied) +
                         "}: config/schema.yaml's reconfigure marks and the node's callback disagree");
}

}  // namespace baxter_pivoting
