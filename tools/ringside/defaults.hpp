// What `ringside sim` and `ringside bout` use when run with no options: the shipped profiles, tree
// and tuning, and the bout asset scripts/setup packs (docs/behaviour.md, "`ringside sim`").
#pragma once
#include <filesystem>
#include <string>

#include "ringside/core/error.hpp"

namespace ringside::cli {

inline constexpr const char* kDefaultAssets = "build/assets/bout.glb";

// annotations/FILE: under the working directory when it is there (a checkout's root), else under
// the source tree this binary was built from.
inline std::string shipped_annotation(const std::filesystem::path& file) {
  const std::filesystem::path relative = std::filesystem::path("annotations") / file;
  std::error_code ec;
  if (std::filesystem::exists(relative, ec)) return relative.string();
  return (std::filesystem::path(RINGSIDE_SOURCE_DIR) / relative).string();
}
// annotations/profiles/NAME.xml.
inline std::string shipped_profile(const std::string& name) { return shipped_annotation(std::filesystem::path("profiles") / (name + ".xml")); }
inline std::string shipped_tree() { return shipped_annotation("intention_tree.xml"); }
inline std::string shipped_tuning() { return shipped_annotation("tuning.xml"); }

// The default asset is made by setup, not shipped: when it is missing, say how to make it (a
// path given with --assets gets the loader's own error).
inline Status check_default_assets(const std::string& path) {
  std::error_code ec;
  if (path != kDefaultAssets || std::filesystem::exists(path, ec)) return {};
  return Error::io(path, "no bout asset here (the default --assets); make it with scripts/setup or "
                         "`ringside pack --repertoire annotations/repertoire.xml -o build/assets/bout.glb`, or pass --assets");
}

}  // namespace ringside::cli
