#include "dashboard/assets.h"

namespace lmsim::dashboard {

extern const Asset kEmbeddedAssets[];  // assets_embedded.cpp, generated
extern const size_t kEmbeddedAssetCount;

const Asset* find_asset(const std::string& path) {
  const std::string p = path == "/" ? "/index.html" : path;
  for (size_t i = 0; i < kEmbeddedAssetCount; ++i)
    if (p == kEmbeddedAssets[i].path) return &kEmbeddedAssets[i];
  return nullptr;
}

}  // namespace lmsim::dashboard
