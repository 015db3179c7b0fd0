#pragma once
// Reading typed fields of a JSON manifest with one-line errors that name the file and the field (core-private).
#include <cstddef>
#include <array>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "sosvr/core/data/sos_manifest.hpp"

namespace sosvr::json_fields {

/// Parses JSON text; throws sosvr::Error naming `source` and, for a syntax error, its line.
nlohmann::json parseDocument(std::span<const std::byte> bytes, const std::string& source);

/// The field `key` of `object`; throws "<where>: missing \"key\"".
const nlohmann::json& field(const nlohmann::json& object, const char* key, const std::string& where);
/// A number (throws unless it is one).
double number(const nlohmann::json& object, const char* key, const std::string& where);
/// A non-empty string.
std::string text(const nlohmann::json& object, const char* key, const std::string& where);
/// A distance that may be written "inf" (JSON has no infinity).
double distanceOrInf(const nlohmann::json& object, const char* key, const std::string& where);
/// A file name that stays inside the manifest's folder (no absolute path, no "..").
std::string relativeFile(const nlohmann::json& object, const char* key, const std::string& where);

/// A manifest's top level: an object whose "format" is `format` and "version" the integer `version`; it is returned.
const nlohmann::json& requireFormat(const nlohmann::json& doc, const char* format, int version, const std::string& source);

/// The "panoramas" object of a manifest: top_left … bottom_right, each {"color": FILE, "depth": FILE}, in kPanoramas order.
std::array<PanoramaFiles, 4> panoramaFiles(const nlohmann::json& doc, const std::string& source);

}  // namespace sosvr::json_fields
