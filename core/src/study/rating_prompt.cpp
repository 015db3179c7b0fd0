#include "sosvr/core/study/rating_prompt.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

std::string_view ccrLabel(int rating) {
  static constexpr std::array<std::string_view, 7> kLabels = {"Much worse", "Worse",  "Slightly worse", "The same",
                                                              "Slightly better", "Better", "Much better"};
  if (rating < kLowestRating || rating > kHighestRating) throw Error("rating " + std::to_string(rating) + " is outside -3 ... +3");
  return kLabels[static_cast<size_t>(rating - kLowestRating)];
}

std::optional<int> RatingPrompt::apply(RatingInput input) {
  switch (input) {
    case RatingInput::Lower: selected_ = std::max(kLowestRating, selected_ - 1); break;
    case RatingInput::Higher: selected_ = std::min(kHighestRating, selected_ + 1); break;
    case RatingInput::Confirm: return selected_;
  }
  return std::nullopt;
}

}  // namespace sosvr
