#include "egoreach/core/task/trial_record.h"

namespace egoreach::task {
namespace {

metrics::Trajectory slice(const metrics::Trajectory& trajectory, double start_s, double end_s) {
  metrics::Trajectory out;
  for (const metrics::TrajectorySample& s : trajectory) {
    if (s.time_s >= start_s && s.time_s <= end_s)
      out.push_back(s);
  }
  return out;
}

}  // namespace

const char* to_string(TargetRole role) {
  switch (role) {
    case TargetRole::kChest:
      return "chest";
    case TargetRole::kLeg:
      return "leg";
    case TargetRole::kAir:
      break;
  }
  return "air";
}

void compute_trial_metrics(TrialRecord& record, const metrics::MetricsOptions& options) {
  record.reaches.clear();
  for (std::size_t i = 1; i < record.targets.size(); ++i) {
    const TargetRecord& target = record.targets[i];
    if (!target.shown_s || !target.activated_s)
      continue;
    ReachRecord reach;
    reach.target = static_cast<int>(i);
    reach.start_s = *target.shown_s;
    reach.end_s = *target.activated_s;
    reach.target_world_m = target.position_world_m;
    metrics::ReachContext context;
    context.go_time_s = reach.start_s;
    context.target_pos_m = glm::dvec3(target.position_world_m);
    context.trunk = record.trunk;
    auto real = metrics::compute_reach_metrics(slice(record.real_hand, reach.start_s, reach.end_s),
                                               context, options);
    if (real)
      reach.real = std::move(real).value();
    else
      reach.real_error = real.error();
    auto displayed = metrics::compute_reach_metrics(
        slice(record.displayed_hand, reach.start_s, reach.end_s), context, options);
    if (displayed)
      reach.displayed = std::move(displayed).value();
    else
      reach.displayed_error = displayed.error();
    record.reaches.push_back(std::move(reach));
  }
}

}  // namespace egoreach::task
