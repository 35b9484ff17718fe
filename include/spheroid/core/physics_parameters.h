#ifndef spheroid_core_physics_parameters_h
#define spheroid_core_physics_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace Spheroid
{
  /**
   * The physics a scene may switch on (subsection "Physics"); every default
   * is the paper's: no gravity, no surface tension, creeping flow.  A term that
   * is off is not assembled.
   */
  struct PhysicsParameters
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);

    /// The sample's weight less the ambient medium's buoyancy, per unit
    /// volume, (rho_s - rho_a) g [N/m^3], acting along -z.
    double
    buoyant_weight_density() const
    {
      return (sample_density - ambient_density) * gravity;
    }

    /// Whether gravity moves the sample at all: a neutrally buoyant sample
    /// feels none (the ambient medium's own weight is balanced by its
    /// hydrostatic pressure, which both models leave out).
    bool
    has_net_weight() const
    {
      return buoyant_weight_density() != 0;
    }

    double gravity         = 0;     ///< g [m/s^2]
    double sample_density  = 1000;  ///< rho_s [kg/m^3]
    double ambient_density = 1000;  ///< rho_a [kg/m^3]
    double surface_tension = 0;     ///< gamma [N/m], fluid only
    bool   inertia         = false; ///< fluid only: rho Du/Dt, else Stokes
  };
} // namespace Spheroid

#endif
