// The study tools: plans, ratings, the analysis, head statistics and the synthetic head motion.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/study/head_motion.hpp"
#include "sosvr/core/study/interactive_session.hpp"
#include "sosvr/core/study/study.hpp"
#include "sosvr/core/study/study_session.hpp"

namespace sosvr {
namespace {

TEST(StudyPlan, EverySubjectSeesAllThirtyOrderedPairsOnce) {
  const auto plan = makeStudyPlan(5, 42);
  ASSERT_EQ(plan.size(), 150u);
  for (int s = 1; s <= 5; ++s) {
    std::set<std::pair<int, int>> pairs;
    for (const auto& t : plan)
      if (t.subject == s) pairs.insert({t.firstMode, t.secondMode});
    EXPECT_EQ(pairs.size(), 30u);
    for (const auto& [a, b] : pairs) EXPECT_NE(a, b);
  }
  EXPECT_EQ(formatStudyPlanCsv(makeStudyPlan(5, 42)), formatStudyPlanCsv(plan));  // reproducible from its seed
  EXPECT_NE(formatStudyPlanCsv(makeStudyPlan(5, 43)), formatStudyPlanCsv(plan));
  EXPECT_THROW(makeStudyPlan(0, 1), Error);
}

// Synthetic ratings from a known "true" matrix: subject noise averages out, so the analysis must recover it.
std::vector<StudyRating> ratingsFrom(const std::array<double, kStudyModes>& quality, int subjects, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.7);
  std::vector<StudyRating> out;
  for (const auto& t : makeStudyPlan(subjects, seed)) {
    const double r = std::round(quality[static_cast<size_t>(t.secondMode - 1)] - quality[static_cast<size_t>(t.firstMode - 1)] + noise(rng));
    out.push_back({t, static_cast<int>(std::clamp(r, -3.0, 3.0))});
  }
  return out;
}

TEST(StudyAnalysis, RecoversAKnownMatrixAndIsAntisymmetric) {
  const std::array<double, kStudyModes> quality = {-1.0, -1.0, 0.3, 0.4, 0.6, 1.2};
  const StudyAnalysis a = analyzeStudy(ratingsFrom(quality, 400, 3));
  EXPECT_EQ(a.subjects, 400);
  EXPECT_EQ(a.ratings, 400 * 30);
  for (int i = 0; i < kStudyModes; ++i)
    for (int j = 0; j < kStudyModes; ++j) {
      EXPECT_DOUBLE_EQ(a.matrix[i][j], -a.matrix[j][i]);
      EXPECT_NEAR(a.matrix[i][j], quality[j] - quality[i], 0.08) << i << "," << j;
    }
  EXPECT_TRUE(a.findings[0].supported);   // horizontal parallax
  EXPECT_TRUE(a.findings[1].supported);   // vertical parallax
  EXPECT_TRUE(a.findings[2].supported);   // stereo with full parallax
  EXPECT_FALSE(a.findings[3].supported);  // no stereo gain without parallax (equal qualities)
}

TEST(StudyAnalysis, StandardErrorsMatchAHandComputation) {
  // Two subjects, one trial each: (1 → 2) rated +2 and +1. Mode 2's per-subject scores: 2, 1 → MOS 1.5,
  // SE = sd/√n = 0.7071/1.4142 = 0.5. Mode 1's: −2, −1 → −1.5, same SE.
  const std::vector<StudyRating> r = {{{1, 1, 1, 2}, 2}, {{2, 1, 1, 2}, 1}};
  const StudyAnalysis a = analyzeStudy(r);
  EXPECT_DOUBLE_EQ(a.mos[1], 1.5);
  EXPECT_DOUBLE_EQ(a.mos[0], -1.5);
  EXPECT_NEAR(a.mosSe[1], 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(a.matrix[0][1], 1.5);
  EXPECT_DOUBLE_EQ(a.matrix[1][0], -1.5);
  EXPECT_NEAR(studentT95(1), 12.706, 1e-9);
  EXPECT_NEAR(studentT95(100), 1.984, 0.005);
}

std::string ratingError(const std::string& text) {
  try {
    parseStudyRatingsCsv(std::as_bytes(std::span(text.data(), text.size())), "ratings.csv");
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(StudyRatings, RejectBadInputNamingFileAndLine) {
  const std::string header = "subject,trial,first_mode,second_mode,rating\n";
  EXPECT_EQ(ratingError(header + "1,1,2,5,3\n"), "accepted");
  EXPECT_NE(ratingError(header + "1,1,2,5,4\n").find("ratings.csv:2: rating 4 is outside -3 ... +3"), std::string::npos);
  EXPECT_NE(ratingError(header + "1,1,2,7,1\n").find("ratings.csv:2: unknown mode 7"), std::string::npos);
  EXPECT_NE(ratingError(header + "1,1,3,3,1\n").find("with itself"), std::string::npos);
  EXPECT_NE(ratingError(header + "1,1,2,5\n").find("ratings.csv:2: 4 fields"), std::string::npos);
  EXPECT_NE(ratingError(header + "1,x,2,5,1\n").find("column trial: 'x' is not an integer"), std::string::npos);
  EXPECT_EQ(ratingError(""), "ratings.csv: empty ratings file (no header line)");
  EXPECT_EQ(ratingError(header), "ratings.csv: no ratings after the header");
}

TEST(HeadStats, NinetiethPercentilesOfConstructedTrajectories) {
  // 10 samples at horizontal radii 0.01 … 0.10 and heights −0.05 … +0.04: p90 = 9th smallest.
  std::vector<TrajectorySample> t;
  for (int i = 1; i <= 10; ++i) {
    TrajectorySample s;
    s.pose.position = {0.0, (i - 6) * 0.01, -0.01 * i};
    t.push_back(s);
  }
  const HeadStats s = headStats({t});
  EXPECT_EQ(s.samples, 10);
  EXPECT_NEAR(s.horizontalP90, 0.09, 1e-12);
  EXPECT_NEAR(s.verticalP90, 0.04, 1e-12);  // |y| sorted: 0,.01,.01,.02,.02,.03,.03,.04,.04,.05
  EXPECT_THROW(headStats({}), Error);
}

TEST(HeadMotion, SyntheticMotionMatchesThePapersBoundsWithinFivePercent) {
  // Recorded as the study does (reset to the origin every 10 s stimulus), the paper's Fig. 4 bounds hold.
  const auto motion = synthesizeHeadMotion(3600.0, 5, kStimulusSeconds);
  ASSERT_EQ(motion.size(), 3600u * 90u);
  const HeadStats s = headStats({motion});
  EXPECT_NEAR(s.horizontalP90, 0.30, 0.30 * 0.05);
  EXPECT_NEAR(s.verticalP90, 0.085, 0.085 * 0.05);
  for (size_t k = 0; k < motion.size(); k += 900) EXPECT_EQ(motion[k].pose.position, glm::dvec3(0.0)) << k;
  EXPECT_EQ(synthesizeHeadMotion(2.0, 5, kStimulusSeconds)[100].pose.position, motion[100].pose.position);  // seeded
}

TEST(HeadMotion, AContinuousMotionPlayedThroughASessionHasThePapersBoundsPerStimulus) {
  // The session resets each stimulus itself; its recorded trajectories are what head-stats measures.
  const auto plan = makeStudyPlan(6, 3);
  TrajectoryPoseSource poses(synthesizeHeadMotion(plan.size() * 21.5 + 5.0, 11));
  const SessionResult r = runStudySession(plan, poses, {.rate = [](const StudyTrial&) { return 0; }});
  std::vector<std::vector<TrajectorySample>> trajectories;
  for (const auto& stimulus : r.stimuli) trajectories.push_back(stimulus.trajectory);
  const HeadStats s = headStats(trajectories);
  EXPECT_NEAR(s.horizontalP90, 0.30, 0.30 * 0.05);
  EXPECT_NEAR(s.verticalP90, 0.085, 0.085 * 0.05);
}

TEST(HeadMotion, ContinuousMotionIsSmoothAndStartsAtTheOriginLookingForward) {
  const auto motion = synthesizeHeadMotion(600.0, 8);
  EXPECT_EQ(motion[0].pose.position, glm::dvec3(0.0));
  EXPECT_NEAR(std::abs(motion[0].pose.orientation.w), 1.0, 0.03);  // some pitch and roll, no heading
  // No jump between frames larger than a fast head moves in 11 ms (2 m/s).
  double fastest = 0.0;
  for (size_t i = 1; i < motion.size(); ++i) fastest = std::max(fastest, glm::length(motion[i].pose.position - motion[i - 1].pose.position));
  EXPECT_LT(fastest * 90.0, 2.0);
}

TEST(HeadMotion, CalibrationOfLongStimuliTendsToTwiceTheStationaryVariance) {
  // Reset displacement x(τ) − x(0) has variance 2σ²(1 − ρ(τ)) → 2σ² for τ ≫ 1/ω: σ is the stationary one / √2.
  const double stationary = 0.30 / std::sqrt(2.0 * std::log(10.0));
  EXPECT_NEAR(calibratedHeadSigma(0.30, 0.9, 5000.0, 1.0 / 1.5, true), stationary / std::sqrt(2.0), stationary * 0.01);
  const double vertical = 0.085 / 1.6448536269514722;
  EXPECT_NEAR(calibratedHeadSigma(0.085, 0.9, 5000.0, 1.0 / 1.5, false), vertical / std::sqrt(2.0), vertical * 0.01);
  // Short stimuli need more motion for the same bounds (the head has less time to wander).
  EXPECT_GT(calibratedHeadSigma(0.30, 0.9, 10.0, 1.0 / 1.5, true), stationary / std::sqrt(2.0));
}

}  // namespace
}  // namespace sosvr

namespace sosvr {
namespace {

std::span<const std::byte> asBytes(const std::string& text) { return std::as_bytes(std::span(text.data(), text.size())); }

TEST(StudySession, RecordsEachStimulusFromTheOriginAndAsksAgainOnABadRating) {
  const auto plan = makeStudyPlan(1, 4);
  const std::vector<StudyTrial> trials(plan.begin(), plan.begin() + 3);
  TrajectoryPoseSource poses(synthesizeHeadMotion(80.0, 9));
  int asked = 0;
  auto rate = [&](const StudyTrial&) { return ++asked % 2 == 1 ? 7 : 2; };  // every first answer is out of range
  int frames = 0;
  const SessionResult r = runStudySession(trials, poses, {.rate = rate, .onFrame = [&](const StimulusRecord&, int) { ++frames; }});
  ASSERT_EQ(r.ratings.size(), 3u);
  EXPECT_EQ(asked, 6);
  for (const auto& rating : r.ratings) EXPECT_EQ(rating.rating, 2);
  ASSERT_EQ(r.stimuli.size(), 6u);
  EXPECT_EQ(frames, 6 * 900);
  for (const auto& s : r.stimuli) {
    ASSERT_EQ(s.trajectory.size(), 900u);  // 10 s at 90 Hz
    EXPECT_EQ(s.trajectory[0].pose.position, glm::dvec3(0.0));  // position reset, orientation kept
    EXPECT_EQ(s.mode, s.first ? s.trial.firstMode : s.trial.secondMode);
  }
  // The orientation carries over: stimulus B starts where the head was turned after the rest.
  EXPECT_NE(r.stimuli[1].trajectory[0].pose.orientation, glm::dquat(1, 0, 0, 0));
  auto never = [](const StudyTrial&) { return -9; };
  EXPECT_THROW(runStudySession(trials, poses, {.rate = never}), Error);
}

TEST(StudySession, APlansTimingSetsTheStimulusLengthAndTheSessionWaitsForTheRating) {
  // A pilot's shortened timing travels in the plan file; the live clock moves the next trial past a slow answer.
  const auto plan = parseStudyPlanCsv(asBytes(formatStudyPlanCsv(makeStudyPlan(1, 4, {2.0, 0.5}))), "pilot.csv");
  ASSERT_EQ(plan.size(), 30u);
  EXPECT_DOUBLE_EQ(plan[0].timing.stimulusSeconds, 2.0);
  EXPECT_DOUBLE_EQ(plan[0].timing.restSeconds, 0.5);
  const std::vector<StudyTrial> trials(plan.begin(), plan.begin() + 2);
  TrajectoryPoseSource poses(synthesizeHeadMotion(60.0, 9));
  std::vector<double> waits;
  double wallClock = 0.0;
  const SessionResult r = runStudySession(trials, poses, {
      .rate = [&](const StudyTrial&) { wallClock += 7.25; return 1; },  // each answer takes 7.25 s after the stimuli
      .waitUntil = [&](double t) { waits.push_back(t); wallClock = std::max(wallClock, t); },
      .now = [&] { return wallClock; }});
  ASSERT_EQ(r.stimuli.size(), 4u);
  for (const auto& s : r.stimuli) EXPECT_EQ(s.trajectory.size(), 180u);  // 2 s at 90 Hz
  // Trial 1: A at 0, B at 2.5, its last frame at 2.5 + 179/90, the answer 7.25 s later; trial 2 starts then.
  const double answered = 2.5 + 179.0 / 90.0 + 7.25;
  const std::vector<double> starts = {0.0, 2.5, answered, answered + 2.5};
  for (size_t k = 0; k < starts.size(); ++k) EXPECT_NEAR(waits[k * 181], starts[k], 1e-12) << k;
}

TEST(StudySession, PlanTimingColumnsAreCheckedLineByLine) {
  auto parse = [](const std::string& text) { return parseStudyPlanCsv(asBytes(text), "plan.csv"); };
  const std::string header = "subject,trial,first_mode,second_mode,first_start_s,second_start_s,rating_at_s\n";
  EXPECT_DOUBLE_EQ(parse(header + "1,1,2,3,0,11.5,21.5\n")[0].timing.stimulusSeconds, 10.0);
  EXPECT_DOUBLE_EQ(parse("subject,trial,first_mode,second_mode\n1,1,2,3\n")[0].timing.restSeconds, kRestSeconds);
  auto message = [&](const std::string& text) {
    try {
      parse(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(header + "1,1,2,3,0,11.5,abc\n"), "plan.csv:2: column rating_at_s: 'abc' is not a number of seconds");
  EXPECT_EQ(message(header + "1,1,2,3,0,5,21.5\n"), "plan.csv:2: a rest must last 0 to 600 s");  // B longer than A
  EXPECT_EQ(message(header + "1,1,2,3,0,0.05,0.1\n"), "plan.csv:2: a stimulus must last 0.1 to 600 s");
  EXPECT_EQ(message(header + "1,1,2,3,1,11.5,21.5\n"), "plan.csv:2: first_start_s must be 0 (times are within the trial)");
  EXPECT_EQ(message("subject,trial,first_mode,second_mode,rating_at_s\n1,1,2,3,4\n"),
            "plan.csv:1: give all three timing columns (first_start_s, second_start_s, rating_at_s) or none");
}

TEST(StudySession, PlanAndRatingsRoundTripThroughCsv) {
  const auto plan = makeStudyPlan(3, 8);
  const std::string csv = formatStudyPlanCsv(plan);
  const auto back = parseStudyPlanCsv(std::as_bytes(std::span(csv.data(), csv.size())), "plan.csv");
  ASSERT_EQ(back.size(), plan.size());
  EXPECT_EQ(back[17].firstMode, plan[17].firstMode);
  ScriptedRater rater(3);
  std::vector<StudyRating> ratings;
  for (const auto& t : back) ratings.push_back({t, rater.rate(t.firstMode, t.secondMode)});
  const std::string text = formatStudyRatingsCsv(ratings);
  EXPECT_EQ(parseStudyRatingsCsv(std::as_bytes(std::span(text.data(), text.size())), "r.csv").size(), ratings.size());
}

// Real time at 90 Hz: frames begun within a period of their time are shown, later ones dropped (the trajectory keeps
// its rate); the rest begins after the last frame.
TEST(StimulusSchedule, ShowsFramesOnTimeDropsLateOnesAndRestsAfterTheLast) {
  StimulusSchedule s;
  EXPECT_TRUE(s.resting());
  const double period = 1.0 / kTrajectoryRate;
  s.frame(0, 4, 10.0);
  EXPECT_FALSE(s.resting());
  EXPECT_TRUE(s.onTime());
  s.frame(1, 4, 10.0 + 1.5 * period);  // half a period late: still shown
  EXPECT_TRUE(s.onTime());
  s.frame(2, 4, 10.0 + 3.1 * period);  // more than a period late: dropped
  EXPECT_FALSE(s.onTime());
  EXPECT_FALSE(s.resting());
  s.frame(3, 4, 10.0 + 3.2 * period);
  EXPECT_TRUE(s.onTime());
  EXPECT_TRUE(s.resting());
  EXPECT_EQ(s.rendered(), 3);
  EXPECT_EQ(s.dropped(), 1);
}

TEST(RatingInteraction, TheKeyboardMovesAndConfirmsAScriptedRaterShowsItsAnswerForASecond) {
  RatingInteraction keyboard(RatingAnswerer::Keyboard, 0, 5.0);
  keyboard.input(SessionInput::Higher);
  keyboard.input(SessionInput::Higher);
  keyboard.input(SessionInput::Lower);
  EXPECT_EQ(keyboard.selected(), 1);
  EXPECT_FALSE(keyboard.answer(100.0));  // waits for the subject, however long
  keyboard.input(SessionInput::Confirm);
  EXPECT_EQ(keyboard.answer(5.0), 1);
  keyboard.input(SessionInput::Lower);  // after the answer, nothing changes it
  EXPECT_EQ(keyboard.answer(5.0), 1);
  EXPECT_THROW(keyboard.input(SessionInput::Stop), OperatorStop);

  RatingInteraction scripted(RatingAnswerer::Scripted, -2, 5.0);
  scripted.input(SessionInput::Higher);  // keys do not answer for a scripted rater
  scripted.input(SessionInput::Confirm);
  EXPECT_EQ(scripted.selected(), -2);
  EXPECT_FALSE(scripted.answer(5.9));
  EXPECT_EQ(scripted.answer(6.1), -2);
  EXPECT_THROW(scripted.input(SessionInput::Stop), OperatorStop);
}

}  // namespace
}  // namespace sosvr
