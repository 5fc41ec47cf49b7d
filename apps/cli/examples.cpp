// The examples each command's --help ends with: one table, so that they read alike and a test can
// run every one of them.
#include "examples.hpp"

namespace blockplan::cli {

const std::vector<CommandExamples>& command_examples() {
  static const std::vector<CommandExamples> table = {
      {"info", {"blockplan info data/real-cad/pump", "blockplan info data/real-cad/as1/as1_pe_203.stp --json"}},
      {"voxelize", {"blockplan voxelize data/module_box -r 2 -o module_box-octrees"}},
      {"generate",
       {"blockplan generate frame --parts 50 -o frame50",
        "blockplan generate tiled --unit data/real-cad/pump --grid 4x4 -o pump4x4"}},
      {"contacts", {"blockplan contacts data/fixtures/cube_notch"}},
      {"dig", {"blockplan dig data/module_box --engine exact"}},
      {"removable", {"blockplan removable data/fixtures/cube_notch --parts cube"}},
      {"plan",
       {"blockplan plan data/real-cad/pump            (writes pump.plan.json here)",
        "blockplan plan my-stl-folder --gravity auto --robots 4 -o plan.json",
        "blockplan plan data/real-cad/pump --objective paper   (the paper's rule, layer by layer)"}},
      {"verify", {"blockplan verify data/real-cad/pump pump.plan.json"}},
      {"simulate", {"blockplan simulate pump.plan.json --robots 1,2,3 --gantt"}},
      {"compare", {"blockplan compare data/module_box --robots 1,2,3"}},
      {"study",
       {"blockplan study data/real-cad/pump --csv study.csv --plot study.png",
        "blockplan study data/module_box --resolutions 2x,1x,0.5 --csv study.csv"}},
      {"render", {"blockplan render data/real-cad/pump pump.plan.json -o pump-pictures"}},
      {"render-cone", {"blockplan render-cone data/fixtures/cube_notch --part cube -o cone.png"}},
      {"export", {"blockplan export data/real-cad/pump pump.plan.json --gltf pump.glb"}},
      {"view", {"blockplan view data/real-cad/pump pump.plan.json -o pump.html   (open it in a browser)"}},
      {"init", {"blockplan init my-stl-folder --units mm --gravity 0,-1,0", "blockplan init model.step --out model"}},
  };
  return table;
}

void add_examples(CLI::App& root) {
  for (const CommandExamples& c : command_examples()) {
    std::string text = "\nExamples:";
    for (const std::string& example : c.examples) text += "\n  " + example;
    root.get_subcommand(c.command)->footer(text);
  }
}

}  // namespace blockplan::cli
