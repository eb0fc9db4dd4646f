#include "session/headless_session.h"

#include <memory>

#include "framework/frame_clock.h"
#include "framework/simulated_input.h"
#include "framework/simulated_subject.h"

namespace egoreach::session {
namespace {

// The simulated patient of the plan, on a fixed 90 Hz clock, showing nothing.
class HeadlessMode final : public PlayMode {
 public:
  explicit HeadlessMode(std::optional<std::string> motion_bvh)
      : motion_bvh_(std::move(motion_bvh)) {}

  Status prepare(const SessionPlan& plan) override {
    auto subject = motion_bvh_ ? games::SimulatedSubject::replay(*motion_bvh_, plan.profile)
                               : games::SimulatedSubject::synthetic(plan.body, plan.profile);
    if (!subject)
      return Error{subject.error()};
    subject_ = std::move(subject).value();
    input_ = std::make_unique<games::SimulatedPatientInput>(subject_->patient());
    return {};
  }
  const BodyModel& body() const override { return subject_->body(); }
  games::InputSource& input() override { return *input_; }
  games::FrameClock& clock() override { return clock_; }

 private:
  std::optional<std::string> motion_bvh_;
  std::unique_ptr<games::SimulatedSubject> subject_;
  std::unique_ptr<games::SimulatedPatientInput> input_;
  games::FixedStepClock clock_{90.0};
};

}  // namespace

Result<HeadlessResult> run_headless_session(const db::Database& database, const db::Principal& who,
                                            const HeadlessOptions& options) {
  HeadlessMode mode(options.motion_bvh);
  return run_session(database, who, options, mode);
}

}  // namespace egoreach::session
