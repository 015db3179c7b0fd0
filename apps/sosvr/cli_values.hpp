#pragma once
// Parsers for option values shared by the subcommands (sizes, angle lists) and CLI11 validators built on them, so a
// malformed value is a usage error (exit 2) with one line naming the option.
#include <string>
#include <vector>
#include <utility>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sosvr/core/geometry/eye_camera.hpp"

namespace sosvr::app {

/// "WxH" with 1 ≤ W, H ≤ 65536; throws sosvr::Error otherwise.
std::pair<int, int> parseSize(const std::string& text);
/// "L,R,U,D" in degrees (XrFovf order, left and down negative) → a validated Fov; throws sosvr::Error otherwise.
Fov parseFovDegrees(const std::string& text);
/// --eye left, right or both as the eye indices (0 left, 1 right).
std::vector<int> eyesNamed(const std::string& eye);
/// A positive length in meters or "inf".
double parseDistanceOrInf(const std::string& text);

/// Checks before any work that `path` can be written: its folder exists and takes a new file there (one is created
/// and removed). Throws sosvr::Error naming the path as given otherwise.
void requireWritableOutput(const std::string& path);

/// Writes `text` all or nothing (a hidden temporary renamed into place).
void writeTextFile(const std::string& path, const std::string& text);
/// writeTextFile of `doc` as indented JSON.
void writeJsonFile(const std::string& path, const nlohmann::json& doc);

/// CLI11 validator wrapping a parser: the parser's message becomes the usage error.
template <typename Parser>
CLI::Validator validatorFrom(Parser parser, const std::string& description) {
  return CLI::Validator(
      [parser](std::string& value) -> std::string {
        try {
          parser(value);
          return {};
        } catch (const std::exception& e) {
          return e.what();
        }
      },
      description);
}

}  // namespace sosvr::app
