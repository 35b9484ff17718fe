// The entries of subsection "Solid solver".

#include <spheroid/core/direct_solver.h>
#include <spheroid/solid/solid_model.h>

namespace Spheroid
{
  namespace Solid
  {
    using namespace dealii;

    void
    SolidSolverParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid solver");
      prm.declare_entry("Displacement degree",
                        "2",
                        Patterns::Integer(2, 4),
                        "Polynomial degree of the displacement; the pressure "
                        "is one degree lower (Taylor-Hood, inf-sup stable).");
      prm.declare_entry("Relative tolerance",
                        "1e-8",
                        Patterns::Double(0, 1),
                        "Newton stops when the residual has fallen by this "
                        "factor ...");
      prm.declare_entry("Absolute tolerance",
                        "1e-8",
                        Patterns::Double(0, 1),
                        "... or is below this fraction of the force scale "
                        "G0 Radius^2.");
      prm.declare_entry("Maximum Newton iterations",
                        "15",
                        Patterns::Integer(1, 200),
                        "Newton iterations with a fresh tangent before a step "
                        "counts as failed and is cut (those on kept factors, "
                        "each reducing the residual tenfold, are not "
                        "counted).");
      prm.declare_entry("Line search steps",
                        "5",
                        Patterns::Integer(0, 30),
                        "Halvings of a Newton update tried when it does not "
                        "reduce the residual.");
      prm.declare_entry("Direct solver",
                        "Amesos_Mumps",
                        Patterns::Selection("Amesos_Mumps|Amesos_Klu"),
                        "Parallel sparse direct solver (Trilinos Amesos) for "
                        "the Newton systems.");
      DirectSolver::declare_ordering_parameter(prm);
      prm.leave_subsection();
    }



    void
    SolidSolverParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid solver");
      displacement_degree   = prm.get_integer("Displacement degree");
      relative_tolerance    = prm.get_double("Relative tolerance");
      absolute_tolerance    = prm.get_double("Absolute tolerance");
      max_newton_iterations = prm.get_integer("Maximum Newton iterations");
      max_line_search_steps = prm.get_integer("Line search steps");
      direct_solver         = prm.get("Direct solver");
      metis_ordering        = (prm.get("Direct solver ordering") == "metis");
      prm.leave_subsection();
    }
  } // namespace Solid
} // namespace Spheroid
