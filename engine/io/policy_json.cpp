#include "engine/io/policy_json.hpp"

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/json_fields.hpp"

namespace tactus::io {

namespace jf = json_fields;
using Json = nlohmann::ordered_json;

Json policy_to_json(const learning::GaussianPolicy& policy) {
  Json j;
  j["mean"] = jf::vector_json(policy.mean());
  j["cov"] = jf::matrix_json(policy.cov());
  return j;
}

learning::GaussianPolicy policy_from_json(const Json& j, const std::string& where) {
  Eigen::VectorXd mean = jf::vector(jf::member(j, "mean", where), where + ".mean");
  Eigen::MatrixXd cov = jf::matrix(jf::member(j, "cov", where), where + ".cov", mean.size(), mean.size());
  try {
    return learning::GaussianPolicy(std::move(mean), std::move(cov));
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

void save_policy(const std::filesystem::path& path, const PolicyFile& file) {
  Json doc;
  doc["format"] = kPolicyFormat;
  doc["version"] = kPolicyVersion;
  doc["parameters"] = file.parameters;
  doc["policy"] = policy_to_json(file.policy);
  write_file_atomic(path, doc.dump(2) + "\n");
}

PolicyFile load_policy(const std::filesystem::path& path) {
  const std::string source = path.string();
  const Json doc = jf::parse(read_file(path), source);
  jf::require_format(doc, kPolicyFormat, kPolicyVersion, source);
  const Json& names = jf::member(doc, "parameters", source);
  if (!names.is_array()) throw InputError(source + ": parameters: expected a list of names");
  std::vector<std::string> parameters;
  for (std::size_t i = 0; i < names.size(); ++i) {
    parameters.push_back(jf::text(names[i], source + ": parameters[" + std::to_string(i) + "]"));
  }
  learning::GaussianPolicy policy = policy_from_json(jf::member(doc, "policy", source), source + ": policy");
  if (static_cast<Eigen::Index>(parameters.size()) != policy.dims()) {
    throw InputError(source + ": parameters: " + std::to_string(parameters.size()) + " names for a policy of " +
                     std::to_string(policy.dims()) + " parameters");
  }
  return PolicyFile{std::move(parameters), std::move(policy)};
}

}  // namespace tactus::io
