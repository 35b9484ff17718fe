// A slightly prolate Newtonian drop in near-vacuum relaxes its second mode
// at the rate 20/19 gamma / (eta R) (Taylor 1932, Rallison 1984; the slow
// exponent of Verification::DropRelaxation): eta = 1 Pa s (Alpha = 0,
// lambda1 = 1e-5 s far below the step), gamma = 1 mN/m, R = 100 um,
// ambient viscosity 1e-3 Pa s (Taylor's formula at this ratio is 0.13 %
// below the vacuum's rate), cells of R/32 at the surface, dt = 2.5 ms to
// 0.1 s, axisymmetric.  The rate is the least-squares slope of ln D,
// D = (H - W) / (H + W), over the rows after the first.  The linear theory
// holds for a vanishing deformation; at a finite one the computed rate is
// lower by an amount about proportional to D0 (-4.3 % at D0 = 0.071,
// -2.1 % at 0.036, -1.4 % at 0.018).  The runs at these three deformations,
// their errors' least-squares line extrapolated to D0 = 0: within 1 % of
// the exact rate (measured -0.48 %), and the error shrinking with D0.

#include <spheroid/verification/drop_relaxation.h>

#include <fstream>
#include <iomanip>
#include <sstream>

#include "drop_tools.h"
#include "verification_tools.h"

using namespace dealii;

namespace
{
  struct RelaxationRate
  {
    double initial_deformation;
    double rate;  ///< [1/s]
    double exact; ///< of DropRelaxation for the scene's material [1/s]
  };

  /// The drop of volume (4/3) pi R^3 with the height @p height.
  RelaxationRate
  run_drop(const std::string &name, const double height)
  {
    const double       R      = 100e-6;
    const double       radius = std::sqrt(R * R * R / (height / 2));
    std::ostringstream size;
    size << std::setprecision(12) << "set Radius = " << radius
         << "\nset Height = " << height << "\n";
    const std::string prm_text =
      R"(
      set Model = fluid
      set Dimension = 2
      set Output directory = )" +
      name + R"(
      subsection Geometry
        set Shape = ellipsoid
)" + size.str() +
      R"(
        set Symmetry = axisymmetric
        set Global refinement = 2
        set Box width = 2
        set Box margin = 0.5
      end
      subsection Fluid solver
        set Ambient viscosity = 1e-3
        set Interface refinement = 1
      end
      subsection Material
        set Young's modulus = 3e5
        set Alpha = 0
        set Relaxation time = 1e-5
        set Beta = 0.5
      end
      subsection Physics
        set Surface tension = 1e-3
      end
      subsection Time stepping
        set Time step = 0.0025
      end
      subsection Loading
        set Plate speed = 0
        set Compression time = 0
        set Hold time = 0
        set Release = instantaneous
        set End time = 0.1
      end
      subsection Output
        set Write fields = false
      end
    )";
    const auto statistics = Testing::run_scene(prm_text);
    Testing::check_volume_kept(statistics, 1e-3);

    ParameterHandler prm;
    Testing::parse(prm, prm_text);
    Spheroid::MaterialParameters material;
    material.parse_parameters(prm);
    prm.enter_subsection("Physics");
    const double surface_tension = prm.get_double("Surface tension");
    prm.leave_subsection();
    const double exact =
      -Spheroid::Verification::DropRelaxation(material, R, surface_tension)
         .exponents()
         .back();
    return {Testing::drop_deformation(statistics).front(),
            Testing::deformation_decay_rate(statistics),
            exact};
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  deallog << "Newtonian drop in near-vacuum, second mode" << std::endl;
  std::vector<RelaxationRate> runs;
  for (const double height : {220e-6, 210e-6, 205e-6})
    runs.push_back(
      run_drop("drop-" + std::to_string(static_cast<int>(height * 1e6)),
               height));
  // The error is linear in D0: its least-squares line's value at D0 = 0.
  double       sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double exact = runs.front().exact;
  std::cout << "  exact rate " << exact << " /s;";
  for (const RelaxationRate &run : runs)
    {
      const double error = run.rate / exact - 1;
      sx += run.initial_deformation;
      sy += error;
      sxx += run.initial_deformation * run.initial_deformation;
      sxy += run.initial_deformation * error;
      std::cout << " D0 = " << run.initial_deformation << ": " << run.rate
                << " /s (" << 100 * error << " %)";
    }
  std::cout << std::endl;
  const double n             = runs.size();
  const double slope         = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double error_at_zero = (sy - slope * sx) / n;
  Testing::check_below("|rate at D0 -> 0 / exact - 1|",
                       std::abs(error_at_zero),
                       1e-2);
  deallog << "the error shrinks with the deformation: "
          << (std::abs(runs[2].rate / exact - 1) <
                    std::abs(runs[1].rate / exact - 1) &&
                  std::abs(runs[1].rate / exact - 1) <
                    std::abs(runs[0].rate / exact - 1) ?
                "yes" :
                "no")
          << std::endl;
}
