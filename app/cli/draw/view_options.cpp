#include "view_options.hpp"

#include <string>

#include "kneering/common/errors.hpp"
#include "unused_options.hpp"

namespace kneering::cli {

void refuse_unused_view_options(const CLI::App& app, ViewKind view) {
  if (view == ViewKind::Knee) {
    refuse_given(app, {"--camera", "--color-by", "--thickness-scale"},
                 "is for the ring's 3D scene, which --view knee does not draw (use --view ring or --view both)");
    for (const CLI::Option* o : app.get_options())
      if (o->get_group() == "Ring, knee and solver" && o->count() > 0 && !o->get_lnames().empty() &&
          o->get_lnames().front() != "knee")
        throw InvalidInput("--" + o->get_lnames().front() +
                           " is an option of the ring, which --view knee does not draw or solve "
                           "(use --view ring or --view both)");
    if (app.count("--knee-model") > 0 && app.count("--knee-models") > 0)
      throw InvalidInput("--knee-model " + app.get_option("--knee-model")->results().front() + " and --knee-models " +
                         app.get_option("--knee-models")->results().front() +
                         ": --view knee draws the models of --knee-models; give only that one");
  }
  if (view == ViewKind::Ring)
    refuse_given(app, {"--knee-models"},
                 "is for the knee view, which --view ring does not draw (use --view knee or --view both; the 3D "
                 "scene's knee is --knee-model)");
}

}  // namespace kneering::cli
