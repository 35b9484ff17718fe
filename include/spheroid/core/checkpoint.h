#ifndef spheroid_core_checkpoint_h
#define spheroid_core_checkpoint_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace Spheroid
{
  /**
   * What the simulator keeps of a run besides the model's state and the
   * mesh: the time loop's position, the statistics rows (exactly, not the
   * 12 digits of the file), the field outputs written so far and the
   * figures of the summary.
   */
  struct RunState
  {
    double       time                 = 0;
    unsigned int step                 = 0;
    double       allowed_time_step    = 0;
    double       wall_time            = 0;
    double       peak_force           = 0;
    double       force_at_end_of_hold = 0;
    bool         hold_completed       = false;
    double       final_height         = 0;

    std::vector<std::string>         statistics_columns;
    std::vector<std::vector<double>> statistics_rows;
    /// IO::FieldOutput::saved_state().
    std::string field_output;

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &time &step &allowed_time_step &wall_time &peak_force
        &force_at_end_of_hold &hold_completed &final_height &statistics_columns
          &statistics_rows &field_output;
    }
  };

  /**
   * The checkpoint of a run in <Output directory>/checkpoint: the mesh with
   * the model's fields attached (p4est's save, files mesh*), and a file
   * "state" with the RunState, the parameters the run had and each rank's
   * own part of the model's state.
   *
   * A checkpoint is written to checkpoint.tmp and then takes the place of
   * the last one by two renames (checkpoint -> checkpoint.old, checkpoint.tmp
   * -> checkpoint); a run killed at any moment leaves a complete checkpoint
   * or checkpoint.old, and find() takes whichever is complete.
   */
  class Checkpoint
  {
  public:
    Checkpoint(const std::string &output_directory,
               const MPI_Comm     mpi_communicator);

    /// The directory of the last complete checkpoint, if there is one.
    std::optional<std::string>
    find() const;

    /// Removes every checkpoint (a run that starts afresh).
    void
    remove_all() const;

    /// Makes an empty checkpoint.tmp and returns where the mesh goes
    /// (collective).
    std::string
    begin_writing() const;

    /// Writes the state file (this rank's part @p rank_state) and puts the
    /// new checkpoint in place of the last one (collective).
    void
    finish_writing(const RunState                           &run_state,
                   const std::map<std::string, std::string> &parameters,
                   const std::string                        &rank_state) const;

    /// What a checkpoint's state file holds, read on every rank.
    struct Contents
    {
      RunState                           run_state;
      std::map<std::string, std::string> parameters;
      /// This rank's part of the model's state.
      std::string rank_state;
      /// The mesh file to load.
      std::string mesh_file;
    };

    /// Reads the checkpoint in @p directory; throws with a message naming
    /// the entry if it was written on another number of ranks.
    Contents
    read(const std::string &directory) const;

  private:
    std::string directory;
    MPI_Comm    mpi_communicator;
  };

  /// Every entry of @p prm as "Subsection/Name" -> value.
  std::map<std::string, std::string>
  flattened_parameters(const dealii::ParameterHandler &prm);

  /// Checks that a run with @p current parameters may continue a checkpoint
  /// written with @p saved: every entry equal but those that only steer
  /// the rest of the run (End time, time stepping, output, checkpoints).
  /// Throws with a message naming the first entry that differs.
  void
  check_resumable(const std::map<std::string, std::string> &saved,
                  const std::map<std::string, std::string> &current);
} // namespace Spheroid

#endif
