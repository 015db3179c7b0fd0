#pragma once
// The perceptual study of the paper: CCR session plans (every ordered pair of the six render modes per subject, in
// random order), the ratings file, and its analysis (the Fig. 3 matrix, Fig. 2 mean opinion scores, the findings as
// statements with confidence intervals).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sosvr {

inline constexpr int kStudyModes = 6;
inline constexpr double kStimulusSeconds = 10.0;  ///< the paper's stimulus length
inline constexpr double kRestSeconds = 1.5;       ///< rest between the two stimuli of a pair

/// How long each stimulus shows and the rest between the two of a pair; the paper's by default. A pilot may shorten
/// them (`sosvr study plan --stimulus-seconds`), and the plan file carries them to `study run`.
struct StudyTiming {
  double stimulusSeconds = kStimulusSeconds;
  double restSeconds = kRestSeconds;
};

/// One comparison: stimulus `firstMode`, rest, stimulus `secondMode`, then a rating of the second relative to the first.
struct StudyTrial {
  int subject = 0;
  int trial = 0;  ///< 1-based position in the subject's session
  int firstMode = 1;
  int secondMode = 2;
  StudyTiming timing{};
};

/// Per subject the 30 ordered pairs of modes 1–6 (each unordered pair in both orders), shuffled with `seed`.
/// Throws sosvr::Error for subjects < 1 or a stimulus outside 0.1 … 600 s or a rest outside 0 … 600 s.
std::vector<StudyTrial> makeStudyPlan(int subjects, std::uint64_t seed, const StudyTiming& timing = {});

/// The plan as CSV: subject,trial,first_mode,second_mode,first_start_s,second_start_s,rating_at_s (times within the
/// trial; the paper's: stimulus at 0 s, rest from 10 s, stimulus at 11.5 s, the rating screen at 21.5 s).
std::string formatStudyPlanCsv(const std::vector<StudyTrial>& plan);

/// Parses a plan written by formatStudyPlanCsv. The timing columns are optional (absent: the paper's timing); given,
/// both stimuli must last equally long. Throws sosvr::Error naming `source` and the line on malformed input.
std::vector<StudyTrial> parseStudyPlanCsv(std::span<const std::byte> text, const std::string& source);

/// A rater for dry runs: rates the second stimulus by the difference of the paper's mean comparative scores (Fig. 3,
/// first row) plus Gaussian noise (σ = 0.8), rounded and clamped to −3 … +3. Deterministic for a seed.
class ScriptedRater {
 public:
  explicit ScriptedRater(std::uint64_t seed);
  int rate(int firstMode, int secondMode);

 private:
  std::uint64_t state_;
};

/// A rating of the second stimulus relative to the first, −3 … +3.
struct StudyRating {
  StudyTrial trial;
  int rating = 0;
};

/// The ratings as CSV: subject,trial,first_mode,second_mode,rating.
std::string formatStudyRatingsCsv(const std::vector<StudyRating>& ratings);

/// Parses `subject,trial,first_mode,second_mode,rating` (header required, columns in any order). Throws sosvr::Error
/// naming `source` and the line for a malformed line, an unknown mode, equal modes, a rating outside −3 … +3, or an
/// empty file.
std::vector<StudyRating> parseStudyRatingsCsv(std::span<const std::byte> text, const std::string& source);

/// A difference of mean opinion scores with its 95% confidence interval (Student t over subjects' paired
/// differences).
struct StudyFinding {
  std::string statement;
  double estimate = 0.0, low = 0.0, high = 0.0;
  bool supported = false;  ///< the interval excludes zero in the stated direction
};

struct StudyAnalysis {
  /// matrix[i][j]: mean score of mode j+1 relative to mode i+1, both presentation orders combined (antisymmetric).
  std::array<std::array<double, kStudyModes>, kStudyModes> matrix{};
  std::array<double, kStudyModes> mos{};    ///< per mode: mean over subjects of the subject's mean relative score
  std::array<double, kStudyModes> mosSe{};  ///< standard error of that mean over subjects
  int subjects = 0;
  int ratings = 0;
  std::vector<StudyFinding> findings;
};

/// Throws sosvr::Error when there are no ratings.
StudyAnalysis analyzeStudy(const std::vector<StudyRating>& ratings);

/// Two-sided 95% Student t quantile for `df` degrees of freedom (exact table to 30, then the normal limit).
double studentT95(int df);

}  // namespace sosvr
