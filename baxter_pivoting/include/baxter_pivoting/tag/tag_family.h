// libapriltag's tag families by name, owned RAII-style. Shared by the tag renderer (which draws
// the family's own bits) and the tag detector, so both always agree on what a family looks like.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct apriltag_family;

namespace baxter_pivoting {

/// Deleter calling the family's own `<name>_destroy`.
struct TagFamilyDeleter {
  void (*destroy)(apriltag_family*) = nullptr;
  void operator()(apriltag_family* family) const {
    if (family != nullptr && destroy != nullptr) destroy(family);
  }
};
using TagFamilyPtr = std::unique_ptr<apriltag_family, TagFamilyDeleter>;

/// A new instance of the family `name` (e.g. "tag36h11"); throws std::invalid_argument naming
/// it when libapriltag has no such family. Each detector needs its own instance (libapriltag
/// stores per-detector decoding tables in it).
TagFamilyPtr createTagFamily(const std::string& name);

/// The family names createTagFamily accepts.
std::vector<std::string> tagFamilyNames();

}  // namespace baxter_pivoting
