#include "kneering/studies/figure_data.hpp"

#include <cstdio>
#include <ostream>

namespace kneering {

namespace {
std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

void write_csv(const FigureData& fig, std::ostream& out) {
  out << "panel,series,x,y\n";
  char buf[64];
  for (const Panel& p : fig.panels)
    for (const Series& s : p.series)
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.10g,%.10g", s.x[i], s.y[i]);
        out << quoted(p.title) << "," << quoted(s.name) << "," << buf << "\n";
      }
  out << "# " << fig.id << ": " << fig.title << "\n";
  for (const Panel& p : fig.panels)
    out << "# panel '" << p.title << "': x = " << p.x_label << ", y = " << p.y_label << "\n";
  for (const std::string& n : fig.notes) out << "# " << n << "\n";
}

}  // namespace kneering
