#include "data/json_fields.hpp"

#include <algorithm>
#include <limits>
#include <string_view>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"

namespace sosvr::json_fields {

using nlohmann::json;

namespace {

int lineOf(std::string_view text, size_t byte) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(std::min(byte, text.size())), '\n'));
}

}  // namespace

json parseDocument(std::span<const std::byte> bytes, const std::string& source) {
  const std::string_view input(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  try {
    return json::parse(input.begin(), input.end());
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const size_t colon = what.find("syntax error");
    throw Error(source + ":" + std::to_string(lineOf(input, e.byte == 0 ? 0 : e.byte - 1)) + ": invalid JSON (" +
                (colon == std::string::npos ? what : what.substr(colon)) + ")");
  } catch (const json::exception& e) {  // a number too large for any type (found by fuzz_sos_manifest)
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    throw Error(source + ": invalid JSON (" + (bracket == std::string::npos ? what : what.substr(bracket + 2)) + ")");
  }
}

const json& field(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) throw Error(where + ": missing \"" + key + "\"");
  return *it;
}

double number(const json& object, const char* key, const std::string& where) {
  const json& v = field(object, key, where);
  if (!v.is_number()) throw Error(where + ": \"" + key + "\" must be a number");
  return v.get<double>();
}

std::string text(const json& object, const char* key, const std::string& where) {
  const json& v = field(object, key, where);
  if (!v.is_string() || v.get<std::string>().empty()) throw Error(where + ": \"" + key + "\" must be a non-empty string");
  return v.get<std::string>();
}

double distanceOrInf(const json& object, const char* key, const std::string& where) {
  const json& v = field(object, key, where);
  if (v.is_string() && (v == "inf" || v == "infinity")) return std::numeric_limits<double>::infinity();
  if (!v.is_number()) throw Error(where + ": \"" + key + "\" must be a number or \"inf\"");
  return v.get<double>();
}

std::string relativeFile(const json& object, const char* key, const std::string& where) {
  std::string name = text(object, key, where);
  if (name.front() == '/' || name.find("..") != std::string::npos)
    throw Error(where + ": \"" + key + "\" must be a file name inside the dataset folder, not '" + name + "'");
  return name;
}

const json& requireFormat(const json& doc, const char* format, int version, const std::string& source) {
  if (!doc.is_object()) throw Error(source + ": top level must be a JSON object");
  if (text(doc, "format", source) != format) throw Error(source + ": \"format\" must be \"" + format + "\"");
  const json& v = field(doc, "version", source);
  if (!v.is_number_integer() || v.get<long long>() != version)
    throw Error(source + ": unsupported version " + v.dump() + " (this sosvr reads version " + std::to_string(version) + ")");
  return doc;
}

std::array<PanoramaFiles, 4> panoramaFiles(const json& doc, const std::string& source) {
  const json& panoramas = field(doc, "panoramas", source);
  if (!panoramas.is_object()) throw Error(source + ": \"panoramas\" must be an object");
  std::array<PanoramaFiles, 4> files;
  for (size_t i = 0; i < 4; ++i) {
    const std::string name(panoramaName(kPanoramas[i]));
    const auto it = panoramas.find(name);
    if (it == panoramas.end() || !it->is_object()) throw Error(source + ": panoramas: missing \"" + name + "\"");
    files[i].color = relativeFile(*it, "color", source + ": " + name);
    files[i].depth = relativeFile(*it, "depth", source + ": " + name);
  }
  return files;
}

}  // namespace sosvr::json_fields
