// Shared by the mlps_skills tests that read the repository's config/ and artifacts/.
#pragma once

#include <filesystem>

namespace mlps_skills {
namespace test {

// The repository root, from this file's location (test -> src/mlps_skills -> src -> root).
inline const std::filesystem::path kRepoRoot =
    (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "..").lexically_normal();

}  // namespace test
}  // namespace mlps_skills
