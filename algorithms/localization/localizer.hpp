#pragma once
// One entry point for the three methods, so evaluation, model files and the CLI treat them alike.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "algorithms/localization/icp.hpp"
#include "algorithms/localization/phor.hpp"
#include "algorithms/localization/voting.hpp"

namespace tactus::localization {

enum class Method { kVoting, kIcp, kPhor };

std::string method_name(Method m);              // "voting", "icp", "phor"
Method method_from_name(const std::string& s);  // throws invalid_argument naming the choices
std::string icp_init_name(IcpInit i);           // "identity", "centroid", "multistart"
IcpInit icp_init_from_name(const std::string& s);

// Every parameter of every method; fit uses the part of the chosen method.
struct LocalizerParams {
  VotingParams voting;
  IcpParams icp;
  PhorParams phor;
};

using LocalizationModel = std::variant<VotingModel, IcpModel, PhorModel>;

Method model_method(const LocalizationModel& model);

// `seed` fixes every random choice (PHOR's k-means start, pairing and sampling; the other
// methods draw nothing).
LocalizationModel fit_model(Method method, const std::vector<TrainingGrasp>& grasps,
                            const LocalizerParams& params, std::uint64_t seed);

// Estimates the pose in the common frame of `grasps` (see ObservedGrasp). PHOR draws from
// Rng(seed), so one call always gives the same result.
PoseEstimate infer_pose(const LocalizationModel& model, const std::vector<ObservedGrasp>& grasps,
                        std::uint64_t seed);

}  // namespace tactus::localization
