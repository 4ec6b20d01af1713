// On-disk cache of the skeleton precompute, keyed by a hash of the geometry, the lights and the
// parameters. Files carry a format version and a payload checksum; a stale, truncated or corrupt file is
// reported and rebuilt. Writes go to a temporary file renamed into place, so concurrent processes never
// see a partial file.
#pragma once
#include <optional>
#include <string>

#include "skeleton/skeleton_precompute.h"

namespace hollow {

inline constexpr std::uint32_t kSkeletonCacheVersion = 8;

std::uint64_t skeletonCacheKey(const Scene& scene, const SkeletonOptions& options);

// $HOLLOW_CACHE_DIR, else $XDG_CACHE_HOME/hollow, else ~/.cache/hollow.
std::string defaultCacheDirectory();

void writeSkeletonCache(const std::string& path, std::uint64_t key, const SkeletonPrecompute& result);

// nullopt with `why` set when the file is missing, of another version or key, truncated or corrupt.
std::optional<SkeletonPrecompute> readSkeletonCache(const std::string& path, std::uint64_t key, std::string& why);

// Loads from the cache when valid, else computes and stores. `status` says which, and why.
SkeletonPrecompute cachedSkeleton(const Scene& scene, const SkeletonOptions& options, const std::string& directory,
                                  std::string& status);

}  // namespace hollow
