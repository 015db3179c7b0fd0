#include "sosvr/core/study/study.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <string_view>

#include "sosvr/core/data/csv.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

// Indices of `columns` in a header row; other columns are an error when `strict`, else ignored.
template <size_t N>
std::array<int, N> headerIndices(const std::vector<std::string_view>& header, const std::array<std::string_view, N>& columns,
                                 bool strict, const std::string& where, const char* expected) {
  std::array<int, N> index;
  index.fill(-1);
  for (size_t i = 0; i < header.size(); ++i) {
    const auto it = std::find(columns.begin(), columns.end(), header[i]);
    if (it != columns.end()) index[static_cast<size_t>(it - columns.begin())] = static_cast<int>(i);
    else if (strict) throw Error(where + ": unknown column '" + std::string(header[i]) + "' (expected " + expected + ")");
  }
  for (size_t c = 0; c < N; ++c)
    if (index[c] < 0) throw Error(where + ": header lacks column " + std::string(columns[c]));
  return index;
}

int integerField(std::string_view f, const std::string& where, std::string_view column) {
  const std::string text(f);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || v < -1000000 || v > 1000000)
    throw Error(where + ": column " + std::string(column) + ": '" + text + "' is not an integer");
  return static_cast<int>(v);
}

// Reads a headed CSV of integer columns: calls row(where, values) for each data line.
template <size_t N>
void integerRows(std::span<const std::byte> bytes, const std::string& source, const std::array<std::string_view, N>& columns,
                 bool strict, const char* expected, const std::function<void(const std::string&, const std::array<int, N>&)>& row,
                 bool& sawHeader) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::array<int, N> index{};
  size_t count = 0;
  sawHeader = false;
  forEachCsvRow(text, [&](int lineNumber, const std::vector<std::string_view>& f) {
    const std::string where = source + ":" + std::to_string(lineNumber);
    if (!sawHeader) {
      index = headerIndices(f, columns, strict, where, expected);
      count = f.size();
      sawHeader = true;
      return;
    }
    if (f.size() != count) throw Error(where + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(count));
    std::array<int, N> v{};
    for (size_t c = 0; c < N; ++c) v[c] = integerField(f[static_cast<size_t>(index[c])], where, columns[c]);
    row(where, v);
  });
}

double secondsField(std::string_view f, const std::string& where, std::string_view column) {
  const std::string text(f);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw Error(where + ": column " + std::string(column) + ": '" + text + "' is not a number of seconds");
  return v;
}

void checkTiming(const StudyTiming& timing, const std::string& where) {
  if (!(timing.stimulusSeconds >= 0.1 && timing.stimulusSeconds <= 600.0))
    throw Error(where + "a stimulus must last 0.1 to 600 s");
  if (!(timing.restSeconds >= 0.0 && timing.restSeconds <= 600.0)) throw Error(where + "a rest must last 0 to 600 s");
}

}  // namespace

std::vector<StudyTrial> makeStudyPlan(int subjects, std::uint64_t seed, const StudyTiming& timing) {
  if (subjects < 1) throw Error("a study plan needs at least one subject");
  checkTiming(timing, "");
  std::vector<StudyTrial> plan;
  for (int s = 1; s <= subjects; ++s) {
    std::vector<std::pair<int, int>> pairs;
    for (int a = 1; a <= kStudyModes; ++a)
      for (int b = 1; b <= kStudyModes; ++b)
        if (a != b) pairs.emplace_back(a, b);
    // One engine per subject from (seed, subject): adding subjects never reshuffles the earlier ones.
    std::mt19937_64 engine(seed * 1000003ull + static_cast<std::uint64_t>(s));
    std::shuffle(pairs.begin(), pairs.end(), engine);
    for (size_t t = 0; t < pairs.size(); ++t)
      plan.push_back({s, static_cast<int>(t) + 1, pairs[t].first, pairs[t].second, timing});
  }
  return plan;
}

std::string formatStudyPlanCsv(const std::vector<StudyTrial>& plan) {
  std::string out = "subject,trial,first_mode,second_mode,first_start_s,second_start_s,rating_at_s\n";
  char line[160];
  for (const auto& t : plan) {
    const double second = t.timing.stimulusSeconds + t.timing.restSeconds;
    std::snprintf(line, sizeof line, "%d,%d,%d,%d,0,%.10g,%.10g\n", t.subject, t.trial, t.firstMode, t.secondMode, second,
                  second + t.timing.stimulusSeconds);
    out += line;
  }
  return out;
}

std::vector<StudyTrial> parseStudyPlanCsv(std::span<const std::byte> bytes, const std::string& source) {
  static constexpr std::array<std::string_view, 4> kColumns = {"subject", "trial", "first_mode", "second_mode"};
  static constexpr std::array<std::string_view, 3> kTimes = {"first_start_s", "second_start_s", "rating_at_s"};
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::vector<StudyTrial> out;
  std::array<int, 4> index{};
  std::array<int, 3> times{-1, -1, -1};
  size_t count = 0;
  bool header = false;
  forEachCsvRow(text, [&](int lineNumber, const std::vector<std::string_view>& f) {
    const std::string where = source + ":" + std::to_string(lineNumber);
    if (!header) {
      index = headerIndices(f, kColumns, false, where, "");
      for (size_t c = 0; c < kTimes.size(); ++c) {
        const auto it = std::find(f.begin(), f.end(), kTimes[c]);
        if (it != f.end()) times[c] = static_cast<int>(it - f.begin());
      }
      const auto given = std::count_if(times.begin(), times.end(), [](int i) { return i >= 0; });
      if (given != 0 && given != 3) throw Error(where + ": give all three timing columns (first_start_s, second_start_s, rating_at_s) or none");
      count = f.size();
      header = true;
      return;
    }
    if (f.size() != count) throw Error(where + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(count));
    std::array<int, 4> v{};
    for (size_t c = 0; c < 4; ++c) v[c] = integerField(f[static_cast<size_t>(index[c])], where, kColumns[c]);
    if (v[2] < 1 || v[2] > kStudyModes || v[3] < 1 || v[3] > kStudyModes || v[2] == v[3])
      throw Error(where + ": modes must be two different numbers 1-6");
    StudyTrial trial{v[0], v[1], v[2], v[3], {}};
    if (times[0] >= 0) {
      std::array<double, 3> t{};
      for (size_t c = 0; c < 3; ++c) t[c] = secondsField(f[static_cast<size_t>(times[c])], where, kTimes[c]);
      const double first = t[1] - t[0], second = t[2] - t[1];  // stimulus A plus the rest; stimulus B
      trial.timing = {second, first - second};
      if (std::abs(t[0]) > 1e-9) throw Error(where + ": first_start_s must be 0 (times are within the trial)");
      checkTiming(trial.timing, where + ": ");
    }
    out.push_back(trial);
  });
  if (out.empty()) throw Error(source + ": empty plan");
  return out;
}

std::string formatStudyRatingsCsv(const std::vector<StudyRating>& ratings) {
  std::string out = "subject,trial,first_mode,second_mode,rating\n";
  for (const auto& r : ratings)
    out += std::to_string(r.trial.subject) + "," + std::to_string(r.trial.trial) + "," + std::to_string(r.trial.firstMode) + "," +
           std::to_string(r.trial.secondMode) + "," + std::to_string(r.rating) + "\n";
  return out;
}

ScriptedRater::ScriptedRater(std::uint64_t seed) : state_(seed) {}

int ScriptedRater::rate(int firstMode, int secondMode) {
  // Fig. 3, first row: each mode's mean score relative to mode 1.
  static constexpr double kQuality[kStudyModes] = {0.0, -0.0882, 1.2353, 1.2647, 1.1471, 2.0};
  std::mt19937_64 engine(state_++);
  const double r = kQuality[secondMode - 1] - kQuality[firstMode - 1] + std::normal_distribution<double>(0.0, 0.8)(engine);
  return static_cast<int>(std::clamp(std::round(r), -3.0, 3.0));
}

std::vector<StudyRating> parseStudyRatingsCsv(std::span<const std::byte> bytes, const std::string& source) {
  static constexpr std::array<std::string_view, 5> kColumns = {"subject", "trial", "first_mode", "second_mode", "rating"};
  std::vector<StudyRating> out;
  bool header = false;
  integerRows<5>(bytes, source, kColumns, true, "subject,trial,first_mode,second_mode,rating",
                 [&](const std::string& where, const std::array<int, 5>& v) {
    if (v[2] < 1 || v[2] > kStudyModes || v[3] < 1 || v[3] > kStudyModes)
      throw Error(where + ": unknown mode " + std::to_string(v[2] < 1 || v[2] > kStudyModes ? v[2] : v[3]) + " (modes are 1-6)");
    if (v[2] == v[3]) throw Error(where + ": a trial compares mode " + std::to_string(v[2]) + " with itself");
    if (v[4] < -3 || v[4] > 3) throw Error(where + ": rating " + std::to_string(v[4]) + " is outside -3 ... +3");
    out.push_back({{v[0], v[1], v[2], v[3], {}}, v[4]});
  }, header);
  if (!header) throw Error(source + ": empty ratings file (no header line)");
  if (out.empty()) throw Error(source + ": no ratings after the header");
  return out;
}

double studentT95(int df) {
  static constexpr double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return INFINITY;
  if (df <= 30) return kTable[df - 1];
  return 1.959964 + 2.4 / df;  // approaches the normal quantile; within 0.3% of the exact value above 30
}

StudyAnalysis analyzeStudy(const std::vector<StudyRating>& ratings) {
  if (ratings.empty()) throw Error("no ratings to analyze");
  StudyAnalysis a;
  a.ratings = static_cast<int>(ratings.size());
  std::array<std::array<double, kStudyModes>, kStudyModes> sum{}, n{};
  // Per subject: sum and count of each mode's score relative to the other mode of its trials.
  std::map<int, std::array<std::pair<double, int>, kStudyModes>> perSubject;
  for (const auto& r : ratings) {
    const int i = r.trial.firstMode - 1, j = r.trial.secondMode - 1;
    sum[static_cast<size_t>(i)][static_cast<size_t>(j)] += r.rating;  // j relative to i
    sum[static_cast<size_t>(j)][static_cast<size_t>(i)] -= r.rating;  // and i relative to j, by antisymmetry
    n[static_cast<size_t>(i)][static_cast<size_t>(j)] += 1;
    n[static_cast<size_t>(j)][static_cast<size_t>(i)] += 1;
    auto& s = perSubject[r.trial.subject];
    s[static_cast<size_t>(j)].first += r.rating, s[static_cast<size_t>(j)].second += 1;
    s[static_cast<size_t>(i)].first -= r.rating, s[static_cast<size_t>(i)].second += 1;
  }
  for (size_t i = 0; i < kStudyModes; ++i)
    for (size_t j = 0; j < kStudyModes; ++j) a.matrix[i][j] = n[i][j] > 0 ? sum[i][j] / n[i][j] : 0.0;
  a.subjects = static_cast<int>(perSubject.size());
  // MOS per mode: mean over subjects of each subject's mean relative score; SE = sd / √subjects.
  std::vector<std::array<double, kStudyModes>> subjectMos;
  for (const auto& [subject, modes] : perSubject) {
    std::array<double, kStudyModes> m{};
    for (size_t k = 0; k < kStudyModes; ++k) m[k] = modes[k].second ? modes[k].first / modes[k].second : 0.0;
    subjectMos.push_back(m);
  }
  const double s = static_cast<double>(subjectMos.size());
  for (size_t k = 0; k < kStudyModes; ++k) {
    double mean = 0.0, var = 0.0;
    for (const auto& m : subjectMos) mean += m[k] / s;
    for (const auto& m : subjectMos) var += (m[k] - mean) * (m[k] - mean);
    a.mos[k] = mean;
    a.mosSe[k] = subjectMos.size() > 1 ? std::sqrt(var / (s - 1.0) / s) : 0.0;
  }
  // The paper's findings, as paired differences of per-subject MOS (modes: 1 mono-3dof … 6 stereo-6dof).
  auto finding = [&](const std::string& text, int better, int worse) {
    std::vector<double> d;
    for (const auto& m : subjectMos) d.push_back(m[static_cast<size_t>(better - 1)] - m[static_cast<size_t>(worse - 1)]);
    double mean = 0.0, var = 0.0;
    for (double x : d) mean += x / d.size();
    for (double x : d) var += (x - mean) * (x - mean);
    const double half = d.size() > 1 ? studentT95(static_cast<int>(d.size()) - 1) * std::sqrt(var / (d.size() - 1.0) / d.size()) : INFINITY;
    a.findings.push_back({text, mean, mean - half, mean + half, mean - half > 0.0});
  };
  finding("horizontal parallax improves mono (mode 3 over mode 1)", 3, 1);
  finding("vertical parallax improves mono further (mode 5 over mode 3)", 5, 3);
  finding("stereo helps with full parallax (mode 6 over mode 5)", 6, 5);
  finding("stereo helps without parallax (mode 2 over mode 1)", 2, 1);
  finding("stereo helps with horizontal parallax only (mode 4 over mode 3)", 4, 3);
  return a;
}

}  // namespace sosvr
