#pragma once
// The self-touch game: touch highlighted spots on one's own body with the playing hand:
// the other shoulder (the top of the contralateral upper arm), the same-side thigh, the
// chest (the contralateral chest landmark, the thesis's chest target) and the head (the
// forehead). Each trial highlights one spot, in blocks of the four in seeded random order;
// the displayed hand must touch it (a self-contact on the spot, body_target.h) and hold for
// the dwell before the time limit, then return to where it started. Because the distortion
// is egocentric, a real touch is a displayed touch at any gain. A trial succeeds when the
// spot was touched in time.
// Units: seconds, metres.

#include <array>
#include <memory>
#include <span>

#include "egoreach/core/calibration/seeded_rng.h"
#include "framework/game.h"
#include "framework/target_sequence_trial.h"

namespace egoreach::games {

enum class BodySpot { kShoulder, kThigh, kChest, kHead };
inline constexpr int kBodySpotCount = 4;
const char* to_string(BodySpot spot);

// The spot as a skin target for this hand on this body; errors name what the body lacks.
Result<SequenceTarget> body_spot_target(const BodyModel& body, task::Handedness hand, BodySpot spot,
                                        float radius_m);

class SelfTouchGame final : public Game {
 public:
  static constexpr std::string_view kName = "self-touch";
  static constexpr std::string_view kDescription =
      "touch highlighted spots on your own body: shoulder, thigh, chest, head";
  static std::span<const ParameterSpec> parameters();

  static Result<std::unique_ptr<Game>> create(const GameSetup& setup);

  std::string_view name() const override { return kName; }
  Status start_trial(const TrialStart& start) override;
  TrialPhase update(const GameFrame& frame) override { return trial_.update(frame); }
  void answer(calibration::Answer, double) override {}
  const Scene& scene() const override { return trial_.scene(); }
  task::TrialRecord end_trial() override;
  std::vector<calibration::NamedValue> summary() const override;

  // The spot the current (or last) trial highlights.
  BodySpot spot() const { return order_[static_cast<std::size_t>(position_)]; }

 private:
  SelfTouchGame(const GameSetup& setup, const GameParameters& parameters,
                std::array<SequenceTarget, kBodySpotCount> spots);
  void shuffle_block();

  GameSetup setup_;
  GameParameters parameters_;
  std::array<SequenceTarget, kBodySpotCount> spots_;
  calibration::SeededRng rng_;
  std::array<BodySpot, kBodySpotCount> order_{};
  int position_ = kBodySpotCount - 1;  // the next trial starts a new block
  TargetSequenceTrial trial_;
  std::array<int, kBodySpotCount> touched_{};
  std::array<int, kBodySpotCount> shown_{};
};

}  // namespace egoreach::games
