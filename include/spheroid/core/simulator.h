#ifndef spheroid_core_simulator_h
#define spheroid_core_simulator_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>

#include <spheroid/contact/plate_contact.h>
#include <spheroid/core/checkpoint.h>
#include <spheroid/core/material_parameters.h>
#include <spheroid/core/physics_model.h>
#include <spheroid/core/run_parameters.h>
#include <spheroid/geometry/sample_geometry.h>

#include <spheroid/io/field_output.h>
#include <spheroid/io/statistics_table.h>
#include <spheroid/loading/loading_schedule.h>
#include <string>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace Spheroid
{
  /// The figures a user wants at the end of a run.
  struct RunSummary
  {
    double       peak_force           = 0;     ///< [N]
    double       force_at_end_of_hold = 0;     ///< [N]
    bool         hold_completed       = false; ///< reached the end of the hold
    double       final_height         = 0;     ///< [m]
    double       final_time           = 0;     ///< [s]
    unsigned int n_steps              = 0;
    /// " uN/m" for forces per unit depth (planar 2D), " uN" otherwise.
    std::string force_unit = " uN";
  };

  /// How a run is driven and what it prints, beyond its parameters.
  struct RunOptions
  {
    /// The step lines and the timer summary on screen (rank 0).
    bool verbose = true;
    /// The upper plate's measured travel: times [s] from 0 and approach
    /// [m]; empty: the constant speed of subsection Loading.
    std::vector<double> travel_times, travel_approach;
    /// Material entries whose derivatives the model keeps (where it
    /// provides them), recorded with every statistics row.
    std::vector<std::string> sensitivities;
  };

  /**
   * Owns a run: parameters, mesh, time loop with step cut-back, statistics,
   * field output, checkpoints and timer; the physics sits behind
   * PhysicsModel, chosen by the entry "Model".
   */
  template <int dim>
  class Simulator
  {
  public:
    /// Parses @p prm (already filled from the input file); throws with a
    /// message naming the entry on inconsistent input.
    Simulator(dealii::ParameterHandler &prm,
              const MPI_Comm            mpi_communicator,
              const RunOptions         &options = RunOptions());
    ~Simulator();

    /// Runs the whole protocol; throws if a step fails even at the smallest
    /// step size (the statistics written so far stay valid).
    RunSummary
    run();

    /// Creates the mesh and sets up the model; run() begins with it.
    void
    setup();

    /// Whether run() continues from a checkpoint (Resume computation).
    bool
    resumes() const
    {
      return checkpoint_contents.has_value();
    }

    /// The rows recorded so far.
    const IO::StatisticsTable &
    statistics_table() const
    {
      return *statistics;
    }

    /// Per statistics row: d(force)/d(entry) for each entry of
    /// RunOptions::sensitivities, then d(height)/d(entry).
    const std::vector<std::vector<double>> &
    sensitivity_rows() const
    {
      return sensitivity_table;
    }

    /// The model, for verification that drives it directly after setup().
    PhysicsModel<dim> &
    physics_model()
    {
      return *model;
    }

  private:
    RunSummary
    run_protocol();
    void
    check_consistency() const;
    void
    record_statistics(const double t, const double dt, const StepStatus &);
    /// Creates the mesh of the checkpoint and the model's state on it.
    void
    resume();
    /// Writes a checkpoint of the accepted state (state.time).
    void
    write_checkpoint();
    /// parameters.prm and parameters.json in the Output directory.
    void
    write_parameters() const;
    void
    print_step_line(const unsigned int step,
                    const double       t,
                    const double       dt,
                    const StepStatus  &status) const;

    MPI_Comm                   mpi_communicator;
    dealii::ConditionalOStream pcout;
    /// Made once the parameters are known and dropped before an exception
    /// leaves the simulator: TimerOutput must not die during unwinding.
    std::unique_ptr<dealii::TimerOutput> timer;
    dealii::Timer wall_clock; ///< started at construction

    RunParameters                 run_parameters;
    MaterialParameters            material;
    PhysicsParameters             physics;
    Loading::LoadingSchedule      schedule;
    Geometry::SampleGeometry<dim> geometry;
    Contact::ContactParameters    contact;
    IO::FieldOutput               field_output;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    std::unique_ptr<PhysicsModel<dim>>                model;
    std::unique_ptr<IO::StatisticsTable>              statistics;
    RunSummary                                        summary;

    /// The run's parameters as parameters.prm and parameters.json hold
    /// them, and entry by entry (what a checkpoint records).
    std::string                        parameters_prm, parameters_json;
    std::map<std::string, std::string> parameter_values;
    Checkpoint                         checkpoint;
    /// The checkpoint to continue from, read at construction.
    std::optional<Checkpoint::Contents> checkpoint_contents;
    /// Where the time loop is.
    RunState state;
    /// Wall time of the runs that this one continues [s].
    double earlier_wall_time = 0;
    /// The model keeps sensitivities (RunOptions): one row of
    /// sensitivity_table per statistics row.
    bool                             with_sensitivities = false;
    std::vector<std::vector<double>> sensitivity_table;
    /// The upper plate follows a measured travel (RunOptions).
    bool measured_travel = false;
  };
} // namespace Spheroid

#endif
