#pragma once
// The rating screen's logic: the Comparison Category Rating scale the paper uses (ITU-T P.913's seven grades, the
// second stimulus relative to the first) and a selection moved by keys or a controller, confirmed explicitly.
#include <optional>
#include <string_view>

namespace sosvr {

inline constexpr int kLowestRating = -3;
inline constexpr int kHighestRating = 3;

/// The grade's words: "Much worse" (−3) … "The same" (0) … "Much better" (+3). Throws sosvr::Error outside −3 … +3.
std::string_view ccrLabel(int rating);

/// What a subject can do on the rating screen.
enum class RatingInput { Lower, Higher, Confirm };

/// Starts at 0 ("the same"), so that no grade is suggested; the selection stops at the ends of the scale.
class RatingPrompt {
 public:
  int selected() const { return selected_; }
  /// Moves the selection, or on Confirm returns the selected rating.
  std::optional<int> apply(RatingInput input);

 private:
  int selected_ = 0;
};

}  // namespace sosvr
