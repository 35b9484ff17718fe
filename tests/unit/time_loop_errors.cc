// Checks the core's model registry and the time loop's error policy with a
// probe model registered by this test (no physics: each step succeeds, or
// fails as the test says):
//  - the registry lists the probe beside the program's models, the entry
//    "Model" accepts it, and an unknown name is refused naming the models;
//  - a step that succeeds is accepted: 4 steps of 0.5 s to t = 2 s;
//  - a SolveFailure cuts the step: with Maximum cut-backs = 3 the run tries
//    the first step 4 times (0.5, 0.25, 0.125, 0.0625 s) and stops with the
//    message that the step did not converge at the smallest step;
//  - any other exception is an input error: the run stops at the first
//    attempt with that exception's message, without cutting the step.

#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/grid_generator.h>

#include <spheroid/core/model_registry.h>
#include <spheroid/core/run_parameters.h>
#include <spheroid/core/simulator.h>
#include <spheroid/core/solve_failure.h>

#include <fstream>
#include <string>

#include "check_tools.h"

using namespace dealii;
using UnitTest::check;

namespace
{
  enum class Failure
  {
    none,
    solve,
    input
  };
  Failure      failure  = Failure::none;
  unsigned int attempts = 0;

  template <int dim>
  class ProbeModel : public Spheroid::PhysicsModel<dim>
  {
  public:
    ProbeModel(const Spheroid::SimulationContext<dim> &context,
               ParameterHandler &)
      : context(context)
    {}

    static void
    declare_parameters(ParameterHandler &)
    {}

    void
    create_mesh(const bool) override
    {
      GridGenerator::hyper_cube(context.triangulation, 0, 1e-4);
    }
    void
    setup() override
    {}
    Spheroid::StepStatus
    solve_time_step(const double, const double) override
    {
      ++attempts;
      if (failure == Failure::solve)
        throw Spheroid::SolveFailure("the probe's matrix is singular");
      AssertThrow(failure != Failure::input,
                  ExcMessage("Probe/Entry: not a valid setting."));
      Spheroid::StepStatus status;
      status.converged = true;
      return status;
    }
    void
    accept_time_step() override
    {}
    void
    reject_time_step() override
    {}
    void
    add_statistics(Spheroid::IO::StatisticsTable &statistics) override
    {
      statistics.add_value("height", 1e-4);
      statistics.add_value("force", 0);
      statistics.add_value("volume", 1e-8);
    }
    void
    write_fields(const double) override
    {}
    void
    attach_checkpoint_data() override
    {}
    std::string
    detach_checkpoint_data() override
    {
      return "";
    }
    void
    resume(const std::string &) override
    {}

  private:
    Spheroid::SimulationContext<dim> context;
  };

  const Spheroid::ModelRegistration<ProbeModel>
    registration("probe", "a test's probe", {});

  /// Runs the probe to t = 2 s with steps of 0.5 s; returns the steps
  /// taken, or the error message in @p error.
  unsigned int
  run_probe(const Failure how, std::string &error)
  {
    failure  = how;
    attempts = 0;
    ParameterHandler prm;
    Spheroid::declare_all_parameters(prm);
    prm.parse_input_from_string("set Model = probe\n"
                                "set Dimension = 2\n"
                                "set Output directory = probe-output\n"
                                "subsection Loading\n"
                                "  set Compression time = 1\n"
                                "  set Hold time = 1\n"
                                "  set End time = 2\n"
                                "end\n"
                                "subsection Time stepping\n"
                                "  set Time step = 0.5\n"
                                "  set Maximum cut-backs = 3\n"
                                "end\n");
    Spheroid::RunOptions options;
    options.verbose = false;
    try
      {
        Spheroid::Simulator<2> simulator(prm, MPI_COMM_WORLD, options);
        return simulator.run().n_steps;
      }
    catch (const std::exception &e)
      {
        error = e.what();
        return 0;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  std::string names;
  for (const auto &entry : Spheroid::ModelRegistry::models())
    names += entry.name + " ";
  deallog << "registered models: " << names << std::endl;
  std::string unknown;
  try
    {
      Spheroid::ModelRegistry::find("plastic");
    }
  catch (const std::exception &e)
    {
      unknown = e.what();
    }
  check("an unknown model is refused, naming the entry and the models",
        unknown.find("Model = plastic: no such model; the models are fluid, "
                     "probe, solid.") != std::string::npos,
        unknown);

  std::string        error;
  const unsigned int steps = run_probe(Failure::none, error);
  check("steps that succeed: 4 steps, 4 attempts",
        steps == 4 && attempts == 4 && error.empty(),
        error);

  error.clear();
  run_probe(Failure::solve, error);
  check("a solve failure is cut 3 times: 4 attempts",
        attempts == 4,
        std::to_string(attempts) + " attempts");
  check("... then the run stops: did not converge at the smallest step",
        error.find("did not converge even at the smallest") !=
            std::string::npos &&
          error.find("0.062500 s") != std::string::npos,
        error);

  error.clear();
  run_probe(Failure::input, error);
  check("an input error ends the run at the first attempt",
        attempts == 1,
        std::to_string(attempts) + " attempts");
  check("... with its own message",
        error.find("Probe/Entry: not a valid setting.") != std::string::npos &&
          error.find("did not converge") == std::string::npos,
        error);
}
