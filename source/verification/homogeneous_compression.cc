#include <spheroid/verification/homogeneous_compression.h>

#include <algorithm>
#include <cmath>

namespace Spheroid
{
  namespace Verification
  {
    HomogeneousCompression::HomogeneousCompression(
      const MaterialParameters       &material,
      const Loading::LoadingSchedule &schedule,
      const bool                      plane_strain,
      const double                    initial_height,
      const double                    cross_section)
      : equilibrium_modulus(material.equilibrium_shear_modulus())
      , branches(material.maxwell_branches())
      , schedule(schedule)
      , plane_strain(plane_strain)
      , initial_height(initial_height)
      , cross_section(cross_section)
    {}



    HomogeneousCompression
    HomogeneousCompression::for_fluid(const MaterialParameters       &material,
                                      const Loading::LoadingSchedule &schedule,
                                      const bool   plane_strain,
                                      const double initial_height,
                                      const double cross_section)
    {
      HomogeneousCompression solution(
        material, schedule, plane_strain, initial_height, cross_section);
      // Written out from the law in doc/fluid-model.md, not taken from the
      // fluid code.
      const double G0              = material.youngs_modulus / 3;
      const double alpha           = material.alpha;
      const double beta            = material.beta;
      solution.equilibrium_modulus = alpha * G0;
      solution.branches            = {
                   {(1 - alpha) * (1 - beta) * G0, material.relaxation_time}};
      solution.solvent_viscosity =
        (1 - alpha) * beta * material.relaxation_time * G0;
      // A finite remodelling time makes the spring a second Maxwell branch:
      // B obeys the same law as A1 with lambda_r.
      if (std::isfinite(material.remodelling_time) && alpha > 0)
        {
          solution.equilibrium_modulus = 0;
          solution.branches.push_back({alpha * G0, material.remodelling_time});
        }
      return solution;
    }



    double
    HomogeneousCompression::vertical_stress(const double    L,
                                            const Internal &h) const
    {
      // Lateral stretch squared in the lateral direction: 1/L (3D), 1/L^2
      // (plane strain).
      const double lateral_sq = plane_strain ? 1 / (L * L) : 1 / L;
      double       stress     = equilibrium_modulus * (L * L - lateral_sq);
      for (unsigned int i = 0; i < branches.size(); ++i)
        stress += branches[i].shear_modulus *
                  (L * L * h.vertical[i] - lateral_sq * h.lateral[i]);
      return stress;
    }



    double
    HomogeneousCompression::stretch(const double    t,
                                    const Internal &h,
                                    const double    phase_time) const
    {
      if (solvent_viscosity > 0)
        return h.stretch;
      // Free recovery: zero vertical stress, solved in closed form.
      double numerator = equilibrium_modulus, denominator = equilibrium_modulus;
      for (unsigned int i = 0; i < branches.size(); ++i)
        {
          numerator += branches[i].shear_modulus * h.lateral[i];
          denominator += branches[i].shear_modulus * h.vertical[i];
        }
      const double free_stretch =
        std::pow(numerator / denominator, plane_strain ? 0.25 : 1. / 3.);
      if (!schedule.plates_present(phase_time))
        return free_stretch;
      const double plate_stretch =
        (initial_height - schedule.plate_approach(t)) / initial_height;
      // The plates push (stretch below the free one) but never pull.
      return std::min(plate_stretch, free_stretch);
    }



    double
    HomogeneousCompression::stretch_rate(const double    t,
                                         const Internal &h,
                                         const double    phase_time) const
    {
      const double L = h.stretch;
      // Dashpot: 2 eta_s (D_zz - D_lateral) = 3 eta_s e (3D), 4 eta_s e (2D).
      const double dashpot   = (plane_strain ? 4 : 3) * solvent_viscosity;
      const double free_rate = -vertical_stress(L, h) / dashpot;
      if (!schedule.plates_present(phase_time))
        return free_rate;
      const double gap        = initial_height - schedule.plate_approach(t);
      const double plate_rate = -schedule.approach_rate(phase_time) / gap;
      const bool   touching   = L * initial_height >= gap * (1 - 1e-9);
      return (touching && free_rate > plate_rate) ? plate_rate : free_rate;
    }



    HomogeneousCompression::Internal
    HomogeneousCompression::rate(const double    t,
                                 const Internal &h,
                                 const double    phase_time) const
    {
      const double L = stretch(t, h, phase_time);
      // C^-1: lateral L (3D) or L^2 (2D), vertical 1/L^2.
      const double c_lateral  = plane_strain ? L * L : L;
      const double c_vertical = 1 / (L * L);
      Internal     dh         = h;
      for (unsigned int i = 0; i < branches.size(); ++i)
        {
          const double tau = branches[i].relaxation_time;
          dh.lateral[i]    = (c_lateral - h.lateral[i]) / tau;
          dh.vertical[i]   = (c_vertical - h.vertical[i]) / tau;
        }
      dh.stretch =
        solvent_viscosity > 0 ? L * stretch_rate(t, h, phase_time) : 0;
      return dh;
    }



    std::vector<HomogeneousState>
    HomogeneousCompression::solve(const std::vector<double> &times,
                                  const double integration_step) const
    {
      Internal h;
      h.lateral.assign(branches.size(), 1.);
      h.vertical.assign(branches.size(), 1.);
      h.stretch = 1;
      const auto axpy =
        [](const Internal &x, const double a, const Internal &y) {
          Internal z = x;
          for (unsigned int i = 0; i < x.lateral.size(); ++i)
            {
              z.lateral[i] += a * y.lateral[i];
              z.vertical[i] += a * y.vertical[i];
            }
          z.stretch += a * y.stretch;
          return z;
        };

      std::vector<HomogeneousState> states;
      double                        t = 0;
      for (const double target : times)
        {
          while (t < target - 1e-14)
            {
              // Land exactly on the phase boundaries, where the plate
              // velocity jumps.
              double step_end = std::min(target, t + integration_step);
              for (const double b : schedule.phase_boundaries())
                if (b > t + 1e-14 && b < step_end)
                  step_end = b;
              const double   dt = step_end - t;
              const double   tm = t + dt / 2;
              const Internal k1 = rate(t, h, tm);
              const Internal k2 = rate(tm, axpy(h, dt / 2, k1), tm);
              const Internal k3 = rate(tm, axpy(h, dt / 2, k2), tm);
              const Internal k4 = rate(step_end, axpy(h, dt, k3), tm);
              for (unsigned int i = 0; i < branches.size(); ++i)
                {
                  h.lateral[i] += dt / 6 *
                                  (k1.lateral[i] + 2 * k2.lateral[i] +
                                   2 * k3.lateral[i] + k4.lateral[i]);
                  h.vertical[i] += dt / 6 *
                                   (k1.vertical[i] + 2 * k2.vertical[i] +
                                    2 * k3.vertical[i] + k4.vertical[i]);
                }
              h.stretch +=
                dt / 6 *
                (k1.stretch + 2 * k2.stretch + 2 * k3.stretch + k4.stretch);
              // The plates cannot be penetrated: RK4 round-off must not
              // carry the sample through them.
              if (solvent_viscosity > 0 && schedule.plates_present(tm))
                h.stretch = std::min(h.stretch,
                                     (initial_height -
                                      schedule.plate_approach(step_end)) /
                                       initial_height);
              t = step_end;
            }
          const double L      = stretch(target, h, target);
          double       stress = vertical_stress(L, h);
          // The dashpot's stress of the motion that ends at target (none at
          // t = 0, the state of rest).
          if (solvent_viscosity > 0 && target > 0)
            stress += (plane_strain ? 4 : 3) * solvent_viscosity *
                      stretch_rate(target, h, target);
          states.push_back(
            {target, L * initial_height, -stress * cross_section / L});
        }
      return states;
    }
  } // namespace Verification
} // namespace Spheroid
