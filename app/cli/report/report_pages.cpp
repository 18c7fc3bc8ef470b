#include "report_pages.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "kneering/common/units.hpp"
#include "report_figures.hpp"

namespace kneering::cli {

namespace {

using Rows = std::vector<std::vector<std::string>>;
const nlohmann::ordered_json kNull;

const nlohmann::ordered_json& get(const nlohmann::ordered_json& s, const std::string& key) {
  return s.contains(key) ? s.at(key) : kNull;
}
std::string text_of(const nlohmann::ordered_json& s, const std::string& key) {
  return s.contains(key) ? cell_text(s.at(key)) : "-";
}

// The band of a safety factor (MODEL.md §8).
std::string band(const nlohmann::ordered_json& v, double target) {
  if (!v.is_number()) return "fail";
  return std::string(to_string(verdict_for(v.get<double>(), target)));
}

// "theta 35 deg; subject S2; corner h +0.02 mm" from <key>_subject, <key>_corner.
std::string governs(const nlohmann::ordered_json& s, const std::string& key, const std::string& theta_key) {
  std::string where;
  if (!theta_key.empty() && s.contains(theta_key)) where = "theta " + cell_text(s.at(theta_key)) + " deg";
  for (const char* suffix : {"_subject", "_corner"})
    if (s.contains(key + suffix))
      where += (where.empty() ? "" : "; ") + std::string(suffix + 1) + " " + cell_text(s.at(key + suffix));
  return where.empty() ? "-" : where;
}

Rows key_values(const nlohmann::ordered_json& s, const std::vector<std::string>& keys) {
  Rows r;
  for (const std::string& k : keys)
    if (s.contains(k)) r.push_back({k, cell_text(s.at(k))});
  return r;
}

void numbers(PdfDocument& doc, const nlohmann::ordered_json& s, const std::vector<std::string>& keys) {
  doc.table({"assess key", "value"}, key_values(s, keys), {3, 2}, 8.5);
}

void figure(PdfDocument& doc, const ReportInput& in, const FigureData& fig, double aspect, nlohmann::json& layout) {
  const std::string png =
      in.keep_figures.empty() ? "" : (std::filesystem::path(in.keep_figures) / (fig.id + ".png")).string();
  const PdfBox b = place_figure(doc, fig, aspect, png);
  layout.push_back({{"id", fig.id}, {"page", b.page}, {"box_pt", {b.x, b.y, b.width, b.height}}});
}

}  // namespace

std::string cell_text(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string out;
    for (const auto& e : v) out += (out.empty() ? "" : ", ") + cell_text(e);
    return out;
  }
  if (v.is_object()) {
    std::string out;
    for (const auto& [k, e] : v.items()) out += (out.empty() ? "" : ", ") + k + ": " + cell_text(e);
    return out;
  }
  return v.dump();
}

void design_and_verdict_section(PdfDocument& doc, const ReportInput& in) {
  const auto& s = in.assess.at("summary");
  const double target = get(s, "safety_target").is_number() ? s.at("safety_target").get<double>() : 1.5;
  doc.section("1. Design and verdict");
  doc.text("Verdict: " + text_of(s, "verdict") + "   (safety target " + text_of(s, "safety_target") +
               "; pass n >= target, marginal 1 <= n < target, fail n < 1)",
           11);
  doc.heading("Design");
  const RingDesign& d = in.review.design;
  Rows design = key_values(
      s, {"material", "E_GPa", "nu", "yield_mpa", "ultimate_mpa", "endurance_mpa", "R_mm", "b_mm", "h_mm", "knee"});
  design.push_back({"offsets, torsion", std::string(to_string(d.offsets)) + ", " + std::string(to_string(d.torsion))});
  const AssessRow& first = in.review.rows.front();
  const AssessRow& last = in.review.rows.back();
  char range[96];
  std::snprintf(range, sizeof range, "%g to %g deg, %zu angles", rad_to_deg(first.theta), rad_to_deg(last.theta),
                in.review.rows.size());
  design.push_back({"theta range", range});
  std::string people = "one subject: the paper's leg, 3.62 kg at r0 = 245.3 mm";
  std::string tolerances = "none: nominal dimensions and material";
  for (const auto& [k, v] : s.items()) {
    if (k.find("population") != std::string::npos || k.find("subjects") != std::string::npos || k == "subject" ||
        k.rfind("height", 0) == 0 || k.rfind("body_mass", 0) == 0 || k.rfind("knee_scale", 0) == 0)
      design.push_back({k, cell_text(v)});
    if (k.rfind("tol_", 0) == 0) design.push_back({k, cell_text(v)});
  }
  design.push_back({"subject or population", s.contains("population") ? text_of(s, "population") : people});
  if (!s.contains("tol_h_mm") && !s.contains("tolerances")) design.push_back({"tolerances", tolerances});
  doc.table({"item", "value"}, design, {2, 3}, 8.5);

  doc.heading("Verdict table");
  struct C {
    const char* name;
    const char* key;
    const char* theta;
    bool factor;
  };
  const C criteria[] = {
      {"strength (n_y)", "yield_safety_factor", "theta_min_yield_sf_deg", true},
      {"fatigue (n_f)", "fatigue_safety_factor", "", true},
      {"sensor (min |dX_e/dtheta|, mm/deg)", "min_sensitivity_mm_per_deg", "theta_min_sensitivity_deg", false},
      {"validity (warnings)", "warnings", "", false},
      {"wearer burden (max |delta tau_a|, N m)", "max_delta_tau_a_Nm", "", false}};
  Rows rows;
  for (const C& c : criteria) {
    std::string b;
    if (c.factor)
      b = band(get(s, c.key), target);
    else if (std::string(c.key) == "min_sensitivity_mm_per_deg")
      b = get(s, "monotonic") == true ? "pass" : "fail";
    else if (std::string(c.key) == "warnings")
      b = get(s, "warnings") == 0 ? "pass" : "marginal (not in verdict)";
    else
      b = "informative";
    rows.push_back({c.name, text_of(s, c.key), b, governs(s, c.key, c.theta)});
  }
  doc.table({"criterion", "value", "band", "governs at"}, rows, {3.2, 1.2, 1.6, 2.6}, 8.5);
  doc.text("Values are those of `" + in.assess_command +
               "`, printed with 6 significant digits. Section 7 lists "
               "every entry of its summary and table.",
           8);
}

void figure_sections(PdfDocument& doc, const ReportInput& in, nlohmann::json& layout) {
  const auto& s = in.assess.at("summary");
  doc.section("2. Strength");
  figure(doc, in, strength_figure(in.review), 0.62, layout);
  numbers(doc, s,
          {"peak_von_mises_MPa", "peak_sigma_MPa", "peak_tau_MPa", "yield_mpa", "endurance_mpa", "yield_safety_factor",
           "theta_min_yield_sf_deg", "theta_max_safe_deg", "safe_over_range", "peak_strain_pct", "winkler_factor"});

  doc.section("3. Fatigue");
  figure(doc, in, fatigue_figure(in.review), 0.45, layout);
  numbers(doc, s, {"fatigue_safety_factor", "fatigue_range_MPa", "fatigue_mean_MPa", "endurance_mpa", "ultimate_mpa"});
  Rows cycles;
  const Material& m = in.review.design.material;
  for (const RainflowCycle& c : in.review.fatigue.cycles) {
    if (cycles.size() >= 12) break;
    char r[32], mean[32], n[32], nf[32];
    std::snprintf(r, sizeof r, "%.6g", c.range * 1e-6);
    std::snprintf(mean, sizeof mean, "%.6g", c.mean * 1e-6);
    std::snprintf(n, sizeof n, "%g", c.count);
    std::snprintf(nf, sizeof nf, "%.6g", goodman_safety_factor(0.5 * c.range, c.mean, m.endurance, m.ultimate));
    cycles.push_back({r, mean, n, nf});
  }
  doc.heading("Rainflow cycles (ASTM E1049-85), Goodman n_f");
  doc.table({"range (MPa)", "mean (MPa)", "count", "n_f"}, cycles, {1, 1, 1, 1}, 8.5);

  doc.section("4. Sensor");
  figure(doc, in, sensor_figure(in.review), 0.75, layout);
  numbers(doc, s,
          {"Xe_min_mm", "Xe_max_mm", "monotonic", "min_sensitivity_mm_per_deg", "theta_min_sensitivity_deg",
           "sensor_resolution_mm", "dead_zone_end_deg", "dead_zone_points"});

  doc.section("5. Wearer");
  figure(doc, in, wearer_figure(in.review), 0.45, layout);
  numbers(doc, s,
          {"max_delta_f_n_N", "max_delta_f_theta_N", "max_delta_tau_a_Nm", "delta_f_n_pct", "delta_f_theta_pct",
           "delta_tau_a_pct"});
  if (in.motion_figures.empty()) return;
  doc.heading("Over the motion " + in.motion_name + " (as kneering-cli gait)");
  for (const FigureData& f : in.motion_figures) figure(doc, in, f, f.id == "gait_forces" ? 0.75 : 0.45, layout);
}

void scene_section(PdfDocument& doc, const ReportInput& in) {
  doc.section("6. 3D scene and knee view");
  char caption[160];
  std::snprintf(caption, sizeof caption,
                "The ring at the governing angle theta = %g deg (smallest n_y), coloured by the von Mises bound "
                "(MPa); below, the knee at the same angle.",
                in.scene_theta_deg);
  doc.text(caption, 9);
  doc.image_png(in.scene_png, doc.reserve(1.0, 0.5));
  doc.image_png(in.knee_png, doc.reserve(1.0, 0.5));
}

namespace {

// The cached 3D check (assess's fea_* keys): how it was run, then one row per angle.
void fea_check_table(PdfDocument& doc, const nlohmann::ordered_json& s) {
  if (!s.contains("fea_theta_deg")) {
    doc.text("No 3D check is cached for this design (kneering-cli fea runs one).", 8.5);
    return;
  }
  const std::string file = std::filesystem::path(cell_text(get(s, "fea_cache_file"))).filename().string();
  doc.text("CalculiX (docs/FEA.md): mesh " + cell_text(get(s, "fea_mesh")) + ", " + cell_text(get(s, "fea_element")) +
               ", grading " + cell_text(get(s, "fea_grading")) + ", increment " + cell_text(get(s, "fea_increment")) +
               "; (fea - rod) / |rod| per angle.\nCached as " + file,
           8.5);
  auto percent = [](const nlohmann::ordered_json& v) {
    if (!v.is_number()) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%+.2f %%", 100 * v.get<double>());
    return std::string(buf);
  };
  Rows rows;
  const auto& deg = s.at("fea_theta_deg");
  for (size_t k = 0; k < deg.size(); ++k)
    rows.push_back({cell_text(deg[k]), percent(s.at("fea_Xe_rel_diff").at(k)), percent(s.at("fea_Mt_rel_diff").at(k)),
                    percent(s.at("fea_vm_interior_rel_diff").at(k))});
  doc.table({"theta (deg)", "X_e", "M_t", "von Mises (interior)"}, rows, {1, 1, 1, 1.6}, 8);
}

}  // namespace

void tables_section(PdfDocument& doc, const ReportInput& in) {
  const auto& s = in.assess.at("summary");
  doc.section("7. Validity, 3D check, population and tolerances");
  doc.heading("Validity warnings");
  std::string warnings;
  if (s.contains("warning"))
    for (const auto& w : s.at("warning"))
      warnings += "- " + cell_text(get(w, "kind")) + ": " + cell_text(get(w, "message")) + "\n";
  doc.text(warnings.empty() ? "none" : warnings, 8.5);
  doc.heading("3D check");
  fea_check_table(doc, s);
  doc.heading("Summary of assess (every entry)");
  Rows pairs;  // two entries per row
  std::vector<std::string> cur;
  for (const auto& [k, v] : s.items()) {
    if (k == "warning" || k == "fea_cache_file" || v.is_array()) continue;  // the 3D check's table has them
    cur.push_back(k);
    cur.push_back(cell_text(v));
    if (cur.size() == 4) pairs.push_back(std::exchange(cur, {}));
  }
  if (!cur.empty()) pairs.push_back(cur);
  doc.table({"key", "value", "key", "value"}, pairs, {2.4, 1.6, 2.4, 1.6}, 7.5);
  // Any other table assess prints (e.g. subjects, corners) as it prints it.
  for (const auto& [k, v] : in.assess.items()) {
    if (k == "columns" || k == "rows" || k == "summary" || !v.is_array() || v.empty() || !v.front().is_object())
      continue;
    std::vector<std::string> header;
    for (const auto& [c, _] : v.front().items()) header.push_back(c);
    Rows r;
    for (const auto& e : v) {
      r.emplace_back();
      for (const std::string& c : header) r.back().push_back(cell_text(get(e, c)));
    }
    doc.heading(k);
    doc.table(header, r, std::vector<double>(header.size(), 1.0), 6.5);
  }
  std::vector<std::string> header;
  for (const auto& c : in.assess.at("columns")) header.push_back(c.get<std::string>());
  Rows r;
  for (const auto& row : in.assess.at("rows")) {
    r.emplace_back();
    for (const std::string& c : header) r.back().push_back(cell_text(get(row, c)));
  }
  doc.heading("Table of assess (every row)");
  doc.table(header, r, std::vector<double>(header.size(), 1.0), 5.5);
}

void reproducibility_section(PdfDocument& doc, const ReportInput& in) {
  doc.section("8. Reproducibility");
  doc.text("kneering " + in.version, 10);
  doc.heading("Commands");
  doc.text("This report:\n" + in.report_command, 8, true);
  doc.text("Its numbers:\n" + in.assess_command, 8, true);
  doc.heading("GUI session (kneering-gui --session FILE)");
  if (!in.session_note.empty()) doc.text(in.session_note, 8);
  if (!in.session_json.empty()) doc.text(in.session_json, 6.5, true);
}

}  // namespace kneering::cli
