#ifndef spheroid_verification_homogeneous_compression_h
#define spheroid_verification_homogeneous_compression_h

#include <spheroid/core/material_parameters.h>
#include <spheroid/loading/loading_schedule.h>

#include <vector>

namespace Spheroid
{
  namespace Verification
  {
    /// Height and plate force of the homogeneous solution at one time.
    struct HomogeneousState
    {
      double time;
      double height; ///< [m]
      double force;  ///< on the upper plate, positive in compression [N]
                     ///< (per unit depth [N/m] in plane strain)
    };

    /**
     * Exact solution of an incompressible sample compressed homogeneously
     * between frictionless plates, for the law of ViscoelasticLaw (neo-Hookean
     * spring plus Maxwell branches with reference-frame tensors H_i), written
     * independently of the finite element code.
     *
     * With vertical stretch L the deformation is F = diag(L^-1/2, L^-1/2, L)
     * (3D, uniaxial) or diag(1/L, L) (plane strain); the branch tensors stay
     * diagonal, dH_i/dt = (C^-1 - H_i)/tau_i, and the lateral stress vanishes,
     * which fixes the pressure.  The vertical stress then is
     *   3D:  G_inf (L^2 - 1/L)     + sum G_i (L^2 h_z - h_r/L),
     *   2D:  G_inf (L^2 - 1/L^2)   + sum G_i (L^2 h_z - h_x/L^2),
     * and the force is -stress times the current cross-section A0/L.  While
     * the sample touches the plates L = gap/H0; when it would pull on them
     * (or they are gone) it recovers freely with zero stress, which gives L
     * in closed form from the h's.  The h's are integrated with classical
     * Runge-Kutta at a step far below the relaxation times.
     *
     * The fluid law (for_fluid()) is the same spring and one Maxwell branch
     * G_m = (1-alpha)(1-beta) G0 (its A1 = F H F^T) plus a dashpot eta_s:
     * the vertical stress gains 3 eta_s e (3D) or 4 eta_s e (2D) with
     * e = dL/dt / L.  Then L becomes a state: in contact it follows the
     * plates, free it moves with the rate that makes the stress vanish,
     * e = -(elastic stress) / (3 or 4 eta_s); the sample is in contact while
     * it touches a plate and would move towards it faster than the plate
     * (the plates push, never pull).  A finite remodelling time lambda_r
     * turns the spring into a second Maxwell branch G_inf, lambda_r.
     */
    class HomogeneousCompression
    {
    public:
      /// @p cross_section: A0 in 3D [m^2], the width W0 in 2D [m].
      HomogeneousCompression(const MaterialParameters       &material,
                             const Loading::LoadingSchedule &schedule,
                             const bool                      plane_strain,
                             const double                    initial_height,
                             const double                    cross_section);

      /// The fluid law's homogeneous solution (G0 = E0/3, beta used).
      static HomogeneousCompression
      for_fluid(const MaterialParameters       &material,
                const Loading::LoadingSchedule &schedule,
                const bool                      plane_strain,
                const double                    initial_height,
                const double                    cross_section);

      /// The solution at the given (increasing) times.
      std::vector<HomogeneousState>
      solve(const std::vector<double> &times,
            const double               integration_step = 1e-3) const;

    private:
      struct Internal
      {
        std::vector<double> lateral;  ///< h_r (3D) or h_x (2D) per branch
        std::vector<double> vertical; ///< h_z per branch
        double              stretch;  ///< L, a state only with a dashpot
      };

      /// L at time t: from the plates or the free recovery (no dashpot),
      /// the state's L otherwise.  @p phase_time picks the phase of the
      /// plates (a time inside the current integration step, since the
      /// schedule gives left limits at phase boundaries).
      double
      stretch(const double t, const Internal &h, const double phase_time) const;
      /// Vertical stress of the spring and the branches (no dashpot).
      double
      vertical_stress(const double L, const Internal &h) const;
      /// e = dL/dt / L with a dashpot.
      double
      stretch_rate(const double    t,
                   const Internal &h,
                   const double    phase_time) const;
      Internal
      rate(const double t, const Internal &h, const double phase_time) const;

      double                     equilibrium_modulus;
      std::vector<MaxwellBranch> branches;
      /// eta_s [Pa s]; zero for the solid.
      double                   solvent_viscosity = 0;
      Loading::LoadingSchedule schedule;
      bool                     plane_strain;
      double                   initial_height;
      double                   cross_section;
    };
  } // namespace Verification
} // namespace Spheroid

#endif
