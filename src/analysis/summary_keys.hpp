#pragma once
// The keys of summary.json, declared once: name, type, unit, when a run writes
// it and what it means. Everything that writes summary.json (run_summary,
// run_analysis, the run command) goes through put_summary_key, which refuses a
// key not declared here; tests/summary_keys_test.cpp checks that every
// declared key is written; docs/file-format.md lists this table.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace capsim {

enum class SummaryKeyPresence {
  Always,          // every run
  Analysis,        // every run whose end-of-run analysis succeeded (also `capsim analyze`)
  AnalysisFailed,  // instead of the Analysis keys, when the analysis could not be done
  BlowUp,          // a run stopped by the blow-up guard
};

struct SummaryKey {
  const char* name;
  const char* type;  // JSON type: number, integer, string, object, list; "or null" when it may be null
  const char* unit;  // SI unit, "1" for a pure number or a fraction, "" for text and objects
  SummaryKeyPresence presence;
  const char* meaning;
};

// In the order of docs/file-format.md.
const std::vector<SummaryKey>& summary_keys();
// The declaration of `name`, or nullptr.
const SummaryKey* find_summary_key(const std::string& name);
// When a key is written, as the docs say it ("always", "after a blow-up", ...).
const char* presence_text(SummaryKeyPresence p);
// j[name] = value; throws capsim::Error ("internal: ...") for a key summary_keys() does not declare.
void put_summary_key(nlohmann::json& j, const std::string& name, nlohmann::json value);

}  // namespace capsim
