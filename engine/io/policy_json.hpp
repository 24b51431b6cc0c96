#pragma once
// JSON form of the REPS search distribution: {"mean": [n], "cov": [n lists of n]}, and the policy
// file {"format": "tactus.gaussian-policy", "version": 1, "parameters": [n names], "policy": {...}}.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/learning/gaussian_policy.hpp"

namespace tactus::io {

nlohmann::ordered_json policy_to_json(const learning::GaussianPolicy& policy);
learning::GaussianPolicy policy_from_json(const nlohmann::ordered_json& j, const std::string& where);

struct PolicyFile {
  std::vector<std::string> parameters;  // names of the entries (e.g. theta_1 .. theta_n)
  learning::GaussianPolicy policy;
};

inline constexpr const char* kPolicyFormat = "tactus.gaussian-policy";
inline constexpr int kPolicyVersion = 1;

void save_policy(const std::filesystem::path& path, const PolicyFile& file);  // atomic
PolicyFile load_policy(const std::filesystem::path& path);

}  // namespace tactus::io
