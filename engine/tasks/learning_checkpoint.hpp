#pragma once
// Learning results and states as JSON, exactly: every floating-point number is written as a C
// hexadecimal float string ("0x1.8p+1"), so a checkpoint read back continues with the same bits
// (docs/hardening.md "Resume"). Used by `learn --resume` and `reproduce all --resume`.
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/tasks/learning.hpp"

namespace tactus::tasks {

using CheckpointJson = nlohmann::ordered_json;

CheckpointJson exact_number(double x);
double exact_number_from(const CheckpointJson& j, const std::string& where);

CheckpointJson learn_result_to_json(const LearnResult& r);
LearnResult learn_result_from_json(const CheckpointJson& j, const std::string& where);
CheckpointJson learn_state_to_json(const LearnState& s);
LearnState learn_state_from_json(const CheckpointJson& j, const std::string& where);

// Call after every checkpoint written. Test hook: with TACTUS_KILL_AFTER_CHECKPOINT=N in the
// environment the process kills itself with SIGKILL right after its N-th checkpoint, so tests can
// stop a run exactly between two updates (docs/hardening.md "Resume").
void checkpoint_written();

// FNV-1a of bytes, 16 hex digits: ties a checkpoint to the input files it was made from.
std::string content_hash(std::string_view bytes);

}  // namespace tactus::tasks
