// The table's header as JSON (policy_table.h), its checks against a task,
// and the text export of a whole table for people and scripts.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "core/policy/grid.h"
#include "core/policy/key_packer.h"
#include "core/policy/policy_table.h"
#include "core/task/task.h"

namespace pddl::core::policy {

nlohmann::json spec_json(const GridSpec& spec);
GridSpec spec_from_json(const nlohmann::json& j);  // throws nlohmann::json exceptions on bad input

nlohmann::json header_json(const PolicyTable& table);
// Fills `table` (all but its entries), `packer`, and the entry counts, from
// the header text; PolicyError (naming `path`) when anything is missing,
// of the wrong type, or inconsistent.
void from_header_json(const std::string& path, const std::string& text, PolicyTable& table, KeyPacker& packer,
                      std::uint64_t& live, std::uint64_t& dead);

// PolicyError unless every atom, fluent, event and durative action the grid
// names is the task's under the same index.
void check_spec_against(const GridSpec& spec, const Task& task);

// The whole table as JSON lines: a first line with the header, then one line
// per entry {"key": ..., "state": "<describe_key>", "decision": ..., "cost_to_go": ...}
// (a dead entry has "decision": null, "cost_to_go": null). At most `limit`
// entries (0 = all).
void export_json_lines(const PolicyTable& table, std::ostream& out, std::size_t limit);

}  // namespace pddl::core::policy
