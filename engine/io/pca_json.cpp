#include "engine/io/pca_json.hpp"

#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/json_fields.hpp"

namespace tactus::io {

namespace jf = json_fields;
using Json = nlohmann::ordered_json;

Json pca_to_json(const PcaModel& model) {
  Json j;
  j["dims"] = model.dims();
  j["count"] = model.count();
  j["sample_count"] = model.sample_count;
  j["total_variance"] = model.total_variance;
  j["mean"] = jf::vector_json(model.mean);
  j["components"] = jf::matrix_json(model.components.transpose());
  j["explained_variance"] = jf::vector_json(model.explained_variance);
  return j;
}

PcaModel pca_from_json(const Json& j, const std::string& where) {
  jf::require_object(j, where);
  const auto get = [&](const char* key) -> const Json& { return jf::member(j, key, where); };
  const auto at = [&](const char* key) { return where + "." + key; };
  PcaModel model;
  const Eigen::Index d = jf::integer(get("dims"), 1, 1000000, at("dims"));
  const Eigen::Index k = jf::integer(get("count"), 1, d, at("count"));
  model.sample_count = static_cast<int>(jf::integer(get("sample_count"), 0, 1000000000, at("sample_count")));
  model.total_variance = jf::finite_number(get("total_variance"), at("total_variance"));
  if (model.total_variance < 0.0) throw InputError(at("total_variance") + ": must be >= 0");
  model.mean = jf::vector(get("mean"), at("mean"), d);
  model.components = jf::matrix(get("components"), at("components"), k, d).transpose();
  model.explained_variance = jf::vector(get("explained_variance"), at("explained_variance"), k);
  for (Eigen::Index c = 0; c < k; ++c) {
    const std::string name = at("components") + "[" + std::to_string(c) + "]";
    const double norm = model.components.col(c).norm();
    if (std::abs(norm - 1.0) > 1e-6) {
      throw InputError(name + ": a principal direction must have unit length, this one has " +
                       std::to_string(norm));
    }
    if (model.explained_variance[c] < 0.0) {
      throw InputError(at("explained_variance") + "[" + std::to_string(c) + "]: must be >= 0");
    }
  }
  return model;
}

void save_pca_model(const std::filesystem::path& path, const PcaModel& model) {
  Json doc;
  doc["format"] = kPcaModelFormat;
  doc["version"] = kPcaModelVersion;
  doc["pca"] = pca_to_json(model);
  write_file_atomic(path, doc.dump(1) + "\n");
}

PcaModel load_pca_model(const std::filesystem::path& path) {
  const std::string source = path.string();
  const Json doc = jf::parse(read_file(path), source);
  jf::require_format(doc, kPcaModelFormat, kPcaModelVersion, source);
  return pca_from_json(jf::member(doc, "pca", source), source + ": pca");
}

}  // namespace tactus::io
