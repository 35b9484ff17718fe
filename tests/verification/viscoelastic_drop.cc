// A slightly prolate drop of the fluid law in near-vacuum (axisymmetric,
// the volume of a sphere of R = 100 um, D0 = (H - W) / (H + W) = 0.071,
// gamma = 1 mN/m, E0 = 60 Pa, alpha = 0.5, beta = 0.9, lambda1 = 1 s: the
// solvent viscosity 9 Pa s, 9,000 times the ambient medium's 1e-3 Pa s;
// cells of R/32 at the surface, dt = 0.04 s to t = 6 s), released stress
// free, against the exact small-deformation relaxation of
// Verification::DropRelaxation:
// - the paper's law: two exponentials towards the arrested deformation
//   G_inf / (G_inf + k) = 0.487 D0 that the spring keeps; the mean of
//   D / D0 over the last second within 1 % of the exact one's (measured
//   0.10 %), the curve within 2 % of D0 (measured 1.75 %: the time step's
//   error in the fast exponential and the finite deformation's);
// - a remodelling time of 2 s: three exponentials and no arrest, the curve
//   within 2 % of D0 (measured 1.8 %).
// The volume is kept in both.

#include <spheroid/verification/drop_relaxation.h>

#include <fstream>

#include "drop_tools.h"
#include "verification_tools.h"

using namespace dealii;

namespace
{
  const double R = 100e-6, gamma_s = 1e-3;

  struct DropComparison
  {
    std::vector<double> time, deformation, exact;
  };

  DropComparison
  run_drop(const std::string &name, const std::string &remodelling_time)
  {
    const std::string prm_text = R"(
      set Model = fluid
      set Dimension = 2
      set Output directory = )" + name +
                                 R"(
      subsection Geometry
        set Shape = ellipsoid
        set Radius = 95.35e-6
        set Height = 220e-6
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
        set Young's modulus = 60
        set Alpha = 0.5
        set Relaxation time = 1
        set Beta = 0.9
        set Remodelling time = )" +
                                 remodelling_time +
                                 R"(
      end
      subsection Physics
        set Surface tension = 1e-3
      end
      subsection Time stepping
        set Time step = 0.04
      end
      subsection Loading
        set Plate speed = 0
        set Compression time = 0
        set Hold time = 0
        set Release = instantaneous
        set End time = 6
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
    const Spheroid::Verification::DropRelaxation drop(material, R, gamma_s);

    DropComparison            result;
    const std::vector<double> D  = Testing::drop_deformation(statistics);
    const double              D0 = D.front();
    result.time                  = statistics.column("time");
    for (unsigned int i = 0; i < D.size(); ++i)
      {
        result.deformation.push_back(D[i] / D0);
        result.exact.push_back(drop.deformation_ratio(result.time[i]));
      }
    std::cout << "  D0 = " << D0 << ", D / D0 at " << result.time.back()
              << " s: " << result.deformation.back() << ", exact "
              << result.exact.back() << ", arrested " << drop.arrested_ratio()
              << std::endl;
    Testing::check_below("max |D / D0 - exact|",
                         Testing::max_difference(result.deformation,
                                                 result.exact,
                                                 1),
                         2e-2);
    return result;
  }

  /// The mean of @p values over the rows with time >= @p from.
  double
  mean_from(const DropComparison      &c,
            const std::vector<double> &values,
            const double               from)
  {
    double       sum = 0;
    unsigned int n   = 0;
    for (unsigned int i = 0; i < c.time.size(); ++i)
      if (c.time[i] >= from)
        {
          sum += values[i];
          ++n;
        }
    return sum / n;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  deallog << "the paper's law: two exponentials and the arrest" << std::endl;
  const DropComparison paper = run_drop("drop-paper", "inf");
  const double         kept  = mean_from(paper, paper.deformation, 5);
  const double         exact = mean_from(paper, paper.exact, 5);
  Testing::check_below("|mean D / D0 over the last second / exact - 1|",
                       std::abs(kept / exact - 1),
                       1e-2);

  deallog << "remodelling time 2 s: three exponentials, no arrest" << std::endl;
  run_drop("drop-remodelling", "2");
}
