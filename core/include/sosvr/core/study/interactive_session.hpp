#pragma once
// The real-time side of a study session shown in a headset, without the display or the keys (`study run` maps its
// window's keys onto SessionInput and draws what these say): the stimulus schedule at 90 Hz with frames dropped when
// rendering falls behind, the rest and stimulus phases, and the rating screen's interaction, keyboard or scripted.
#include <optional>

#include "sosvr/core/study/rating_prompt.hpp"

namespace sosvr {

/// What the subject and the operator can do, whatever the device: the rating screen's three inputs, and stop.
enum class SessionInput { Lower, Higher, Confirm, Stop };

/// Thrown out of the session's hooks when the operator stops it (Escape, or the window closed): the completed trials
/// are kept (completedTrials).
struct OperatorStop {};

/// One stimulus in real time: frame k is due at its start + k / 90 s. A frame not begun within a frame period of
/// its time is dropped, so the recorded trajectory keeps its 90 Hz where the GPU cannot keep up.
class StimulusSchedule {
 public:
  /// Frame 0 begins a stimulus at `now`; the last frame of `frames` starts the rest.
  void frame(int index, int frames, double now);
  /// Whether the frame just begun is on time (render it) or late (count it dropped).
  bool onTime() const { return onTime_; }
  bool resting() const { return resting_; }
  int rendered() const { return rendered_; }
  int dropped() const { return dropped_; }

 private:
  double start_ = 0.0;
  bool resting_ = true, onTime_ = false;
  int rendered_ = 0, dropped_ = 0;
};

/// Who answers the rating screen: the subject with the keyboard, or a scripted rater (a dry run with a display)
/// whose answer is shown for a second.
enum class RatingAnswerer { Keyboard, Scripted };

/// The rating screen of one trial: inputs move and confirm the selection (keyboard only: keys pressed for a
/// scripted rater are ignored); answer() is the rating once given.
class RatingInteraction {
 public:
  RatingInteraction(RatingAnswerer answerer, int scriptedRating, double shownAt);
  /// Stop throws OperatorStop; the others reach the prompt when the keyboard answers.
  void input(SessionInput input);
  /// The rating, once confirmed (keyboard) or shown for a second (scripted).
  std::optional<int> answer(double now) const;
  /// The grade to draw as selected.
  int selected() const;

 private:
  RatingAnswerer answerer_;
  int scriptedRating_;
  double shownAt_;
  RatingPrompt prompt_;
  std::optional<int> answer_;
};

}  // namespace sosvr
