#include <spheroid/core/model_registry.h>
#include <spheroid/core/run_parameters.h>

namespace Spheroid
{
  void
  RunParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    std::string names, help = "Physics model:";
    for (const ModelRegistry::Entry &entry : ModelRegistry::models())
      {
        names += (names.empty() ? "" : "|") + entry.name;
        help += (names == entry.name ? " " : ", ") + entry.name + " (" +
                entry.description + ")";
      }
    prm.declare_entry("Model", "solid", Selection(names), help + ".");
    prm.declare_entry("Dimension",
                      "3",
                      Integer(2, 3),
                      "2 (plane strain / planar flow) or 3.");
    prm.declare_entry("Output directory",
                      "output",
                      DirectoryName(),
                      "Where statistics.csv and the fields go; created if "
                      "missing.");
    prm.declare_entry(
      "Resume computation",
      "auto",
      Selection("auto|true|false"),
      "false: start afresh (a checkpoint in the Output directory is "
      "discarded); true: continue from the checkpoint in the Output "
      "directory (an error if there is none); auto: continue from it if "
      "there is one, else start afresh.");
    prm.enter_subsection("Checkpointing");
    prm.declare_entry("Steps between checkpoints",
                      "0",
                      Integer(0),
                      "0: write no checkpoint; N: write one to <Output "
                      "directory>/checkpoint every N accepted time steps "
                      "and at the end.");
    prm.leave_subsection();
    prm.enter_subsection("Time stepping");
    prm.declare_entry("Time step",
                      "0.5",
                      Double(0),
                      "The largest time step [s]; steps land on the phase "
                      "boundaries and are cut when a step fails.");
    prm.declare_entry("Maximum cut-backs",
                      "10",
                      Integer(0, 40),
                      "How many times a failing step may be halved before the "
                      "run stops.");
    prm.leave_subsection();
  }



  void
  RunParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    model            = prm.get("Model");
    dimension        = prm.get_integer("Dimension");
    output_directory = prm.get("Output directory");
    resume           = prm.get("Resume computation");
    prm.enter_subsection("Checkpointing");
    steps_between_checkpoints = prm.get_integer("Steps between checkpoints");
    prm.leave_subsection();
    prm.enter_subsection("Time stepping");
    time_step     = prm.get_double("Time step");
    max_cut_backs = prm.get_integer("Maximum cut-backs");
    prm.leave_subsection();
    AssertThrow(time_step > 0,
                dealii::ExcMessage(
                  "Time stepping/Time step must be positive."));
    AssertThrow(!output_directory.empty(),
                dealii::ExcMessage("Output directory must not be empty."));
  }
} // namespace Spheroid
