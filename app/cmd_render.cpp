// `fleetbed render RUN_DIR`: render a finished run again from its files (scenario.yaml,
// plan.csv, trace.csv, report.json, convergence.csv) without planning or simulating.
#include "commands.h"
#include "render_options.h"

#include "fleetbed/record/run_folder.h"

#include <iostream>
#include <memory>

namespace fleetbed::app {
namespace {

struct RenderCommandOptions {
  std::string run_dir;
  std::string out;  // empty: the run folder
  RenderOptions render;
};

int run_render_command(const RenderCommandOptions& opt) {
  const RunFolderRead read = read_run_folder(opt.run_dir);
  if (!read.ok()) {
    std::cerr << "fleetbed render: " << read.error << '\n';
    return kExitBadInput;
  }
  const RunRecord& run = read.record;
  if (run.plan.trajectories.empty() && run.trace.empty())
    std::cerr << "fleetbed render: no plan.csv or trace.csv in " << opt.run_dir
              << ": drawing the world and the vehicles at their starts\n";

  RenderOptions render = opt.render;
  if (!render.any()) {  // nothing asked for: what a user usually wants, the video and the figures
    render.video = true;
    render.figures = true;
  }
  return render_run_outputs(render, run, opt.out.empty() ? opt.run_dir : opt.out);
}

}  // namespace

void add_render_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand("render",
                                     "render a finished run folder again (no planning, no "
                                     "simulation); default: --video --figures");
  sub->add_option("run_dir", opt->run_dir, "folder written by `fleetbed run` or `fleetbed plan`")
      ->required();
  sub->add_option("--out,-o", opt->out, "output folder (default: the run folder)");
  add_render_flags(sub, opt->render);
  sub->callback([opt, &selected]() { selected = [opt]() { return run_render_command(*opt); }; });
}

}  // namespace fleetbed::app
