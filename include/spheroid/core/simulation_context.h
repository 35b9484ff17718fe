#ifndef spheroid_core_simulation_context_h
#define spheroid_core_simulation_context_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>

#include <spheroid/contact/plate_contact.h>
#include <spheroid/core/material_parameters.h>
#include <spheroid/core/physics_parameters.h>
#include <spheroid/core/run_parameters.h>
#include <spheroid/geometry/sample_geometry.h>
#include <spheroid/io/field_output.h>
#include <spheroid/loading/loading_schedule.h>

namespace Spheroid
{
  /**
   * What the simulator shares with its model: the parameters of the shared
   * core, the mesh, the timer and the screen.  Everything but the mesh (which
   * a model may refine), the field writer and the timer is read-only.
   */
  template <int dim>
  struct SimulationContext
  {
    MPI_Comm                                           mpi_communicator;
    const RunParameters                               &run;
    const MaterialParameters                          &material;
    const PhysicsParameters                           &physics;
    const Loading::LoadingSchedule                    &schedule;
    const Geometry::SampleGeometry<dim>               &geometry;
    const Contact::ContactParameters                  &contact;
    dealii::parallel::distributed::Triangulation<dim> &triangulation;
    IO::FieldOutput                                   &field_output;
    dealii::TimerOutput                               &timer;
    const dealii::ConditionalOStream                  &pcout;
  };
} // namespace Spheroid

#endif
