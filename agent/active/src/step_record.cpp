#include "step_record.hpp"

#include <cmath>

namespace haif::active {
double round4(double x) { return std::round(x * 10000.0) / 10000.0; }

namespace {

template <class T>
void put(nlohmann::json& out, const char* key, const std::optional<T>& value) {
  if (value) out[key] = *value;
}

void put_rounded(nlohmann::json& out, const char* key, const std::optional<double>& value) {
  if (value) out[key] = round4(*value);
}

void put_json(nlohmann::json& out, const char* key, const nlohmann::json& value) {
  if (!value.is_null()) out[key] = value;
}

}  // namespace

nlohmann::json StepRecord::to_json() const {
  nlohmann::json d = nlohmann::json::object();
  if (believed) d["believed"] = {{"x", believed->x}, {"y", believed->y}, {"dir", believed->dir}};
  put(d, "place", place);
  put_json(d, "place_probabilities", place_probabilities);
  put_rounded(d, "place_error", place_error);
  put(d, "place_event", place_event);
  put(d, "experience", experience);
  if (lost) d["lost"] = true;
  put_json(d, "hypotheses", hypotheses);
  put_json(d, "relocalised", relocalised);
  put_rounded(d, "recheck", recheck);
  if (pose_corrected) d["pose_corrected"] = true;
  put_rounded(d, "separation", separation);
  d["mechanism"] = mechanism;
  put(d, "policy", policy);
  put(d, "policy_kind", policy_kind);
  put_rounded(d, "G", free_energy);
  put_rounded(d, "P", probability);
  put_rounded(d, "info_gain", info_gain);
  put_rounded(d, "map_gain", map_gain);
  put_rounded(d, "model_gain", model_gain);
  put_rounded(d, "ego_gain", ego_gain);
  put_rounded(d, "preference", preference);
  put(d, "policies", policies);
  put(d, "lookahead", lookahead);
  if (continued) d["continued"] = true;
  put(d, "place_route", place_route);
  put(d, "link_closed", link_closed);
  return d;
}

}  // namespace haif::active
