#pragma once
// The JSON form of a PCA model of tactile images (algorithms/tactile/pca.hpp), for skill files
// and `tactus-headless pca --out`. The loader checks every field and throws InputError naming the
// field path; a saved model loads back to the same doubles.
//
// PcaModel (object):
//   {"dims": d, "count": k, "sample_count": n, "total_variance": ..,
//    "mean": [d], "components": [k lists of d]  (components[c] = direction c),
//    "explained_variance": [k]}
// Model file: {"format": "tactus.pca-model", "version": 1, "pca": PcaModel}
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/tactile/pca.hpp"

namespace tactus::io {

nlohmann::ordered_json pca_to_json(const PcaModel& model);
// `where` names the value in messages (e.g. "skill.json: pca").
PcaModel pca_from_json(const nlohmann::ordered_json& j, const std::string& where);

inline constexpr const char* kPcaModelFormat = "tactus.pca-model";
inline constexpr int kPcaModelVersion = 1;

void save_pca_model(const std::filesystem::path& path, const PcaModel& model);  // atomic
PcaModel load_pca_model(const std::filesystem::path& path);

}  // namespace tactus::io
