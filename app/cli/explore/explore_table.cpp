#include "explore_table.hpp"

#include <sstream>

#include "assess_table.hpp"
#include "kneering/common/units.hpp"

namespace kneering::cli {

Table designs_table(const ExploreResult& r) {
  Table t;
  t.columns = {"material", "aspect", "h_mm", "b_mm", "radius_mm", "status"};
  const std::vector<std::string> base_columns = t.columns;
  // Summary keys from a solved design (or a default one: the keys do not depend on the values).
  std::vector<std::string> keys;
  const nlohmann::ordered_json blank = assessment_summary(DesignAssessment{});  // not a temporary: items() refers to it
  for (const auto& [k, v] : blank.items()) keys.push_back(k);
  t.columns.insert(t.columns.end(), keys.begin(), keys.end());
  t.columns.push_back("pareto_front");
  t.columns.push_back("angle_resolution_30_deg");
  for (const DesignOutcome& d : r.designs) {
    std::string status = d.status.text();  // one CSV cell: no commas or line breaks
    for (char& c : status)
      if (c == ',' || c == '\n' || c == '\r') c = ';';
    std::vector<nlohmann::json> row{d.material.name, d.aspect, m_to_mm(d.h), m_to_mm(d.b), m_to_mm(d.R), status};
    if (d.status.ok()) {
      const nlohmann::ordered_json summary = assessment_summary(d.assessment);
      for (const auto& [k, v] : summary.items()) row.push_back(v);
      row.push_back(d.pareto);
      row.push_back(rad_to_deg(d.angle_resolution_30));
    } else {
      row.resize(t.columns.size(), "");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string designs_csv(const ExploreResult& r) {
  std::ostringstream out;
  write_table(designs_table(r), Format::Csv, out);
  return out.str();
}

}  // namespace kneering::cli
