// The chain of a URDF (see urdf_chain.h).
#include "urdf_chain.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <stdexcept>

namespace baxter_pivoting {

UrdfChain parseUrdfChain(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link,
                         const std::string& who) {
  const auto invalid = [&](const std::string& what) { return std::invalid_argument(who + ": " + what); };
  if (urdf_xml.empty()) throw invalid("empty URDF");
  UrdfChain chain;
  chain.model = urdf::parseURDF(urdf_xml);
  if (!chain.model) throw invalid("the URDF could not be parsed");
  if (!chain.model->getLink(base_link)) throw invalid("no link '" + base_link + "' in the URDF");
  urdf::LinkConstSharedPtr link = chain.model->getLink(tip_link);
  if (!link) throw invalid("no link '" + tip_link + "' in the URDF");
  while (link->name != base_link) {
    if (!link->parent_joint || !link->getParent()) throw invalid("link '" + tip_link + "' is not below '" + base_link + "'");
    chain.joints.push_back(link->parent_joint);
    link = link->getParent();
  }
  std::reverse(chain.joints.begin(), chain.joints.end());
  return chain;
}

}  // namespace baxter_pivoting
