#include <spheroid/core/physics_parameters.h>

namespace Spheroid
{
  void
  PhysicsParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Physics");
    prm.declare_entry("Gravity",
                      "0",
                      Double(0),
                      "Gravitational acceleration g along -z [m/s^2]; 0 "
                      "switches gravity off (the paper). The sample then "
                      "feels its weight less the ambient medium's buoyancy, "
                      "(Sample density - Ambient density) g per unit volume, "
                      "and rests on a plate.");
    prm.declare_entry("Sample density",
                      "1000",
                      Double(0),
                      "Density of the sample rho_s [kg/m^3].");
    prm.declare_entry("Ambient density",
                      "1000",
                      Double(0),
                      "Density of the medium around the sample rho_a "
                      "[kg/m^3] (culture medium: about 1000).");
    prm.declare_entry("Surface tension",
                      "0",
                      Double(0),
                      "Surface tension gamma of the sample's free surface "
                      "[N/m], fluid model only; 0 switches it off (the "
                      "paper).");
    prm.declare_entry("Inertia",
                      "false",
                      Bool(),
                      "Fluid model only: whether the flow has inertia, "
                      "rho (du/dt + u . grad u) with rho the sample's or the "
                      "ambient medium's density (semi-implicit: the "
                      "convecting velocity is the last step's); false is "
                      "creeping (Stokes) flow, the paper's.");
    prm.leave_subsection();
  }



  void
  PhysicsParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Physics");
    gravity         = prm.get_double("Gravity");
    sample_density  = prm.get_double("Sample density");
    ambient_density = prm.get_double("Ambient density");
    surface_tension = prm.get_double("Surface tension");
    inertia         = prm.get_bool("Inertia");
    prm.leave_subsection();
  }
} // namespace Spheroid
