#include "engine/io/pca_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus::io {
namespace {

using ::testing::HasSubstr;

PcaModel some_model() {
  Rng rng(9);
  Eigen::MatrixXd f(128, 40);
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 128; ++i) f(i, j) = rng.normal() * (1 + i % 5) / 7.0;
  }
  return fit_pca(f, 2);
}

TEST(PcaJson, FileRoundTripKeepsEveryBit) {
  const PcaModel m = some_model();
  const auto path = std::filesystem::temp_directory_path() / "tactus_pca_roundtrip.json";
  save_pca_model(path, m);
  const PcaModel back = load_pca_model(path);
  EXPECT_EQ(back.mean, m.mean);
  EXPECT_EQ(back.components, m.components);
  EXPECT_EQ(back.explained_variance, m.explained_variance);
  EXPECT_EQ(back.total_variance, m.total_variance);
  EXPECT_EQ(back.sample_count, 40);
  // Same scores from the loaded model.
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(128, 0.5);
  EXPECT_EQ(back.score(x, 1), m.score(x, 1));
  const auto doc = nlohmann::json::parse(read_file(path));
  EXPECT_EQ(doc["format"], "tactus.pca-model");
  EXPECT_EQ(doc["pca"]["components"].size(), 2u);
  EXPECT_EQ(doc["pca"]["components"][0].size(), 128u);
  std::filesystem::remove(path);
}

std::string error_of(nlohmann::ordered_json j) {
  try {
    pca_from_json(j, "skill.json: pca");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PcaJson, ErrorsNameTheField) {
  const nlohmann::ordered_json good = pca_to_json(some_model());
  EXPECT_EQ(error_of(good), "(no error)");
  auto j = good;
  j.erase("mean");
  EXPECT_THAT(error_of(j), HasSubstr("skill.json: pca: missing field 'mean'"));
  j = good;
  j["mean"][3] = "x";
  EXPECT_THAT(error_of(j), HasSubstr("skill.json: pca.mean[3]"));
  j = good;
  j["count"] = 3;
  EXPECT_THAT(error_of(j), HasSubstr("skill.json: pca.components"));
  j = good;
  j["components"][1][0] = 5.0;
  EXPECT_THAT(error_of(j), HasSubstr("pca.components[1]: a principal direction must have unit length"));
  j = good;
  j["explained_variance"][0] = -1.0;
  EXPECT_THAT(error_of(j), HasSubstr("pca.explained_variance[0]"));
}

TEST(PcaJson, WrongFormatOrBrokenFile) {
  const auto path = std::filesystem::temp_directory_path() / "tactus_pca_bad.json";
  write_file_atomic(path, "{\"format\": \"tactus.dmp-model\", \"version\": 1}");
  EXPECT_THROW(load_pca_model(path), InputError);
  write_file_atomic(path, "{\"format\": ");
  try {
    load_pca_model(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not valid JSON"));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tactus::io
