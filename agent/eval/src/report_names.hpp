#pragma once
// What the report calls an agent. An agent run with options is labelled agent@<hash> in the
// results (the hash keeps episode keys apart); a reader needs the options that differ instead:
// "random forward_probability=0.34".
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::eval {

// Display names by agent label, from the episodes' "agent" and "agent_options". A variant is
// named by the options in which it differs from the other variants of its agent (by all its
// options when it is the only one, if they are short); a label without options keeps its name.
// Names stay unique: where two would clash, the labels are kept.
std::map<std::string, std::string> agent_display_names(const std::vector<nlohmann::json>& episodes);

// The options of a variant as "key=value" pairs, nested keys joined with dots ("a.b=1").
std::map<std::string, std::string> flatten_options(const nlohmann::json& options);

}  // namespace haif::eval
