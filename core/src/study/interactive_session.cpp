#include "sosvr/core/study/interactive_session.hpp"

#include "sosvr/core/study/study_session.hpp"

namespace sosvr {

void StimulusSchedule::frame(int index, int frames, double now) {
  constexpr double kFrameSeconds = 1.0 / kTrajectoryRate;
  if (index == 0) {
    resting_ = false;
    start_ = now;
  }
  onTime_ = now - (start_ + index * kFrameSeconds) < kFrameSeconds;
  ++(onTime_ ? rendered_ : dropped_);
  if (index + 1 == frames) resting_ = true;
}

RatingInteraction::RatingInteraction(RatingAnswerer answerer, int scriptedRating, double shownAt)
    : answerer_(answerer), scriptedRating_(scriptedRating), shownAt_(shownAt) {}

void RatingInteraction::input(SessionInput input) {
  if (input == SessionInput::Stop) throw OperatorStop{};
  if (answerer_ != RatingAnswerer::Keyboard || answer_) return;
  const RatingInput rating = input == SessionInput::Lower    ? RatingInput::Lower
                             : input == SessionInput::Higher ? RatingInput::Higher
                                                             : RatingInput::Confirm;
  answer_ = prompt_.apply(rating);
}

std::optional<int> RatingInteraction::answer(double now) const {
  if (answerer_ == RatingAnswerer::Scripted) return now - shownAt_ > 1.0 ? std::optional<int>(scriptedRating_) : std::nullopt;
  return answer_;
}

int RatingInteraction::selected() const { return answerer_ == RatingAnswerer::Scripted ? scriptedRating_ : prompt_.selected(); }

}  // namespace sosvr
