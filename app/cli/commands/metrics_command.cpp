// egoreach-cli metrics: the kinematic metrics of one reach read from a CSV trajectory (SPEC
// section 8). Input: core/metrics/trajectory_csv.h (a header line "t,x,y,z", then one
// sample per line, seconds and metres; an empty or "nan" coordinate is a tracking dropout,
// handled by the dropout rule of core/metrics/dropout_rule.h). The positions are low-pass
// filtered before they are differentiated (core/metrics/position_filter.h; --filter-cutoff
// 0 turns it off for data filtered already). Output: one JSON object with the metrics and
// the rules used.

#include <cstdio>
#include <string>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/json_writer.h"
#include "egoreach/core/metrics/reach_metrics.h"
#include "egoreach/core/metrics/trajectory_csv.h"

namespace egoreach::cli {
namespace {

int fail_usage(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli metrics: %s\n", message.c_str());
  return 2;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli metrics: %s\n", message.c_str());
  return 1;
}

}  // namespace

int run_metrics_command(const std::vector<std::string>& raw_args) {
  const OptionSpec spec{{"in", "onset-threshold", "max-gap", "filter-cutoff"}, {}};
  auto parsed = ArgumentList::parse("metrics", raw_args, spec);
  if (!parsed)
    return fail_usage(parsed.error());
  const ArgumentList& args = parsed.value();
  if (!args.positional().empty())
    return fail_usage("unexpected argument '" + args.positional()[0] + "'");
  const auto in_path = args.value("in");
  if (!in_path)
    return fail_usage("--in TRAJ.csv is required");
  metrics::MetricsOptions options;
  if (args.has("onset-threshold")) {
    const auto fraction = args.number_in("onset-threshold", 0.0, 0.5, "0 to 0.5 of peak speed");
    if (!fraction)
      return fail_usage(fraction.error());
    options.movement.speed_threshold_fraction = fraction.value();
  }
  if (args.has("max-gap")) {
    const auto gap = args.number_in("max-gap", 0.001, 1.0, "0.001 to 1 s");
    if (!gap)
      return fail_usage(gap.error());
    options.dropouts.max_gap_s = gap.value();
  }
  if (args.has("filter-cutoff")) {
    const auto cutoff = args.number("filter-cutoff");
    if (!cutoff)
      return fail_usage(cutoff.error());
    if (!(cutoff.value() >= 0.0))
      return fail_usage("option --filter-cutoff expects a frequency >= 0 Hz (0: no filter)");
    options.filter.cutoff_hz = cutoff.value();
  }

  auto trajectory = metrics::read_trajectory_csv_file(*in_path);
  if (!trajectory)
    return fail(trajectory.error());
  auto result = metrics::compute_reach_metrics(trajectory.value(), {}, options);
  if (!result)
    return fail(*in_path + ": " + result.error());
  const metrics::ReachMetrics& m = result.value();

  JsonWriter json;
  json.begin_object()
      .field("sparc", m.sparc)
      .field("ldlj", m.ldlj)
      .field("peak_speed", m.peak_speed_m_per_s)
      .field("movement_time", m.movement_time_s)
      .field("path_length_ratio", m.path_length_ratio)
      .field("speed_peaks", m.speed_peaks)
      .field("path_length", m.path_length_m)
      .field("onset_time", m.onset_time_s)
      .field("offset_time", m.offset_time_s)
      .field("samples", static_cast<int>(trajectory.value().size()))
      .field("dropped_samples", m.dropped_samples)
      .field("longest_gap", m.longest_gap_s)
      .field("onset_rule", metrics::describe(m.options.movement))
      .field("onset_threshold_fraction", m.options.movement.speed_threshold_fraction)
      .field("onset_min_duration", m.options.movement.min_duration_s)
      .field("filter", metrics::describe(m.options.filter))
      .field("filter_cutoff_hz", m.options.filter.cutoff_hz)
      .field("peak_rule", metrics::describe(m.options.peaks))
      .field("peak_min_prominence_fraction", m.options.peaks.min_prominence_fraction)
      .field("max_gap", m.options.dropouts.max_gap_s)
      .begin_object("sparc_parameters")
      .field("pad_level", m.options.sparc.pad_level)
      .field("cutoff_hz", m.options.sparc.cutoff_hz)
      .field("amplitude_threshold", m.options.sparc.amplitude_threshold)
      .end_object()
      .field("units", "seconds, metres, m/s")
      .end_object();
  std::printf("%s\n", json.str().c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace egoreach::cli
