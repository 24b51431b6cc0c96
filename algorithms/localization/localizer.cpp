#include "algorithms/localization/localizer.hpp"

#include <stdexcept>

namespace tactus::localization {

std::string method_name(Method m) {
  switch (m) {
    case Method::kVoting: return "voting";
    case Method::kIcp: return "icp";
    case Method::kPhor: return "phor";
  }
  return "?";
}

Method method_from_name(const std::string& s) {
  if (s == "voting") return Method::kVoting;
  if (s == "icp") return Method::kIcp;
  if (s == "phor") return Method::kPhor;
  throw std::invalid_argument("unknown localization method '" + s + "'; choose voting|icp|phor");
}

std::string icp_init_name(IcpInit i) {
  switch (i) {
    case IcpInit::kIdentity: return "identity";
    case IcpInit::kCentroid: return "centroid";
    case IcpInit::kMultiStart: return "multistart";
  }
  return "?";
}

IcpInit icp_init_from_name(const std::string& s) {
  if (s == "identity") return IcpInit::kIdentity;
  if (s == "centroid") return IcpInit::kCentroid;
  if (s == "multistart") return IcpInit::kMultiStart;
  throw std::invalid_argument("unknown ICP initialization '" + s +
                              "'; choose identity|centroid|multistart");
}

Method model_method(const LocalizationModel& model) {
  return static_cast<Method>(model.index());
}

LocalizationModel fit_model(Method method, const std::vector<TrainingGrasp>& grasps,
                            const LocalizerParams& params, std::uint64_t seed) {
  switch (method) {
    case Method::kVoting: return fit_voting(grasps, params.voting);
    case Method::kIcp: return fit_icp(grasps, params.icp);
    case Method::kPhor: {
      Rng rng(seed);
      return fit_phor(grasps, params.phor, rng);
    }
  }
  throw std::logic_error("fit_model: unknown method");
}

PoseEstimate infer_pose(const LocalizationModel& model, const std::vector<ObservedGrasp>& grasps,
                        std::uint64_t seed) {
  if (const auto* v = std::get_if<VotingModel>(&model)) return infer_voting(*v, grasps);
  if (const auto* i = std::get_if<IcpModel>(&model)) return infer_icp(*i, grasps);
  Rng rng(seed);
  return infer_phor(std::get<PhorModel>(model), grasps, rng);
}

}  // namespace tactus::localization
