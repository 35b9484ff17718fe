#ifndef spheroid_core_run_parameters_h
#define spheroid_core_run_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace Spheroid
{
  /// The top-level entries, the time-step control (subsection "Time
  /// stepping") and the checkpoints (subsection "Checkpointing").
  struct RunParameters
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);

    std::string  model            = "solid";
    unsigned int dimension        = 3;
    std::string  output_directory = "output";
    double       time_step        = 0.5;
    unsigned int max_cut_backs    = 10;
    /// Resume computation: "auto", "true" or "false".
    std::string  resume                    = "auto";
    unsigned int steps_between_checkpoints = 0;
  };

  /// Declares every entry the program knows, for all models.
  void
  declare_all_parameters(dealii::ParameterHandler &prm);
} // namespace Spheroid

#endif
