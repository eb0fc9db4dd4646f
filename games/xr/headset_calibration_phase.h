#pragma once
// The in-headset calibration before the session's game (SPEC section 3): its own frame loop
// on the headset session runs core's sequence (tracking/calibration_sequence.h: the six
// postures on a fixed schedule, each held posture taken once steady, three attempts). Each
// frame the devices are located and given to the sequence, and a panel before the patient's
// eyes says what to do: the posture asked, its instruction and the seconds left in it, the
// attempt; after a failed attempt, why and when the next one starts. Each failure is also
// written to `log`. On the simulated runtime its scripted patient is told the playing hand
// (and no target) every frame, as during the game.
//
// Without controllers (hand tracking only), each hand's grip is read from its hand-tracking
// wrist as a controller held the default way would sit in it, so the postures are the same
// and the measured grip offset is the default one; the game then tracks the wrists from the
// hand joints.
// Units: seconds of the session clock (headset_session.h), metres; frame: world.

#include <atomic>
#include <cstdio>

#include "egoreach/core/result.h"
#include "egoreach/core/task/thesis_targets.h"
#include "egoreach/core/tracking/calibration_sequence.h"
#include "render/renderer.h"
#include "render/spectator_view.h"
#include "xr/headset_session.h"

namespace egoreach::xr {

struct CalibrationPhaseOptions {
  task::Handedness hand = task::Handedness::kRight;
  render::Renderer* renderer = nullptr;        // null: nothing shown (a headless session)
  render::SpectatorView* spectator = nullptr;  // may be null
  const std::atomic<bool>* stop = nullptr;     // once true, the calibration stops
  std::FILE* log = stderr;                     // each failed attempt, one line
  tracking::SequenceTiming timing;
};

struct CalibrationOutcome {
  tracking::HeadsetCalibration calibration;
  int attempts = 0;  // 1 when the first attempt succeeded
};

// The headset options the calibration's mounts are built with: every tracker and the hand
// joints, for whichever the runtime reports during the game.
tracking::HeadsetOptions calibration_mount_options();

// Runs the calibration until it succeeds. Errors: every attempt failed ("calibration failed
// after 3 attempts: <the last reason>"), the runtime ended the session, a stop request.
Result<CalibrationOutcome> run_headset_calibration(HeadsetSession& session,
                                                   const CalibrationPhaseOptions& options);

}  // namespace egoreach::xr
