// _kneering.commands(): every computing command's options as its CLI11 app
// registers them (the same register_* functions as kneering-cli), for the
// Python functions' argument checks, docstrings and type stubs.
#include <pybind11/pybind11.h>

#include "cli_common.hpp"

namespace py = pybind11;

namespace kneering::python {

namespace {

py::dict describe_option(const CLI::Option& o) {
  py::dict d;
  const auto& names = o.get_lnames();
  const bool positional = names.empty() && o.get_snames().empty();
  d["name"] = names.empty() ? o.get_name() : names.front();
  d["positional"] = positional;
  d["help"] = o.get_description();
  d["default"] = o.get_default_str();
  d["type"] = o.get_type_name();
  d["flag"] = o.get_type_size() == 0;
  d["required"] = o.get_required();
  d["group"] = o.get_group();
  return d;
}

py::dict describe_command(CLI::App& sub) {
  py::list options;
  for (const CLI::Option* o : sub.get_options())
    if (o->get_lnames().empty() || o->get_lnames().front() != "help") options.append(describe_option(*o));
  py::dict d;
  d["description"] = sub.get_description();
  d["options"] = options;
  d["help"] = sub.help();
  return d;
}

}  // namespace

void bind_describe_commands(py::module_& m) {
  m.def(
      "commands",
      [] {
        CLI::App app{"kneering-cli", "kneering-cli"};
        // The computing commands, registered as kneering-cli registers them.
        const cli::Command commands[] = {
            cli::register_knee(app),    cli::register_dynamics(app), cli::register_ring(app),
            cli::register_study(app),   cli::register_sensor(app),   cli::register_assess(app),
            cli::register_explore(app), cli::register_gait(app),     cli::register_rod(app)};
        py::dict out;
        for (const cli::Command& c : commands) out[py::str(c.app->get_name())] = describe_command(*c.app);
        return out;
      },
      "{command: {description, options: [{name, help, default, type, flag, positional, required, group}], help}}\n"
      "from the CLI11 apps of kneering-cli's computing commands.");
}

}  // namespace kneering::python
