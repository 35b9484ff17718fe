#include <deal.II/base/exceptions.h>

#include <spheroid/io/statistics_columns.h>

#include <sstream>

namespace Spheroid
{
  namespace IO
  {
    const std::vector<ColumnDescription> &
    statistics_columns()
    {
      // Forces and areas are of the whole sample, also where a symmetric
      // part of it is computed; in planar 2D they are per unit depth (N/m,
      // m), and volumes are areas (m^2).
      static const std::vector<ColumnDescription> columns = {
        {"time", "s", "time of the accepted step"},
        {"height",
         "m",
         "distance between the lowest and the highest point of the sample"},
        {"force",
         "N",
         "normal force of the upper plate on the sample, positive in "
         "compression (planar 2D: per unit depth, N/m)"},
        {"lower_plate_force",
         "N",
         "the same for the lower plate (it carries the sample's weight when "
         "gravity is on)"},
        {"volume", "m^3", "volume of the sample (planar 2D: area, m^2)"},
        {"volume_change",
         "1",
         "relative change of the computed volume since t = 0, V/V0 - 1: "
         "zero for an exactly incompressible sample; its size measures the "
         "discretisation's volume error (the solid's pressure element, the "
         "fluid's level set)"},
        {"max_penetration",
         "m",
         "solid: largest overlap of the sample with a plate (the penalty "
         "plates let it in a little)"},
        {"contact_area",
         "m^2",
         "solid: area of the sample's surface touching a plate, measured in "
         "the reference configuration (planar 2D: length, m)"},
        {"section_force",
         "N",
         "fluid: force through the mid-plane section, the integral of "
         "-p I + tau over it (eq. 21 of the paper); a second measure of "
         "force without gravity, inertia or surface tension"},
        {"ambient_force",
         "N",
         "fluid: the part of force that acts on the ambient medium in the "
         "plate's region"},
        {"smallest_tensor_eigenvalue",
         "1",
         "fluid: smallest eigenvalue of the elastic tensors A1 and B in the "
         "sample (positive while the tensors are physical)"},
        {"largest_tensor_eigenvalue",
         "1",
         "fluid: largest eigenvalue of A1 and B in the sample"},
        {"pushed_points",
         "count",
         "fluid: surface points that the plates push in this step"},
        {"width", "m", "fluid: the sample's extent sideways"},
        {"neck_radius",
         "m",
         "fusion (a shape without plates): the smallest radius of the "
         "sample across the z axis between the two centres, measured in the "
         "mid-plane z = 0 (planar 2D: the half-width)"},
        {"length",
         "m",
         "fusion (a shape without plates): the sample's extent along z"},
        {"mean_sample_pressure",
         "Pa",
         "fluid: mean pressure in the sample, away from its smoothed "
         "surface"},
        {"max_sample_speed", "m/s", "fluid: largest speed in the sample"},
        {"sample_velocity",
         "m/s",
         "fluid: mean vertical velocity of the sample"},
        {"dofs", "count", "degrees of freedom of the model's main system"},
        {"krylov_iterations",
         "count",
         "fluid with Stokes solver = iterative: FGMRES iterations of the "
         "step"},
        {"plate_approach",
         "m",
         "how far the upper plate has moved towards the lower one since "
         "t = 0"},
        {"time_step", "s", "size of the step that ended at time"},
        {"nonlinear_iterations",
         "count",
         "solid: Newton iterations of the step; fluid: contact iterates "
         "(Stokes solves until the set of pushed points settles)"},
        {"linear_iterations",
         "count",
         "solid: linear solver iterations of the step (a direct solve "
         "counts one); fluid: Stokes solves"},
        {"cells", "count", "active cells of the mesh"},
        {"wall_time", "s", "wall-clock time since the start of the run"}};
      return columns;
    }



    const ColumnDescription &
    describe_column(const std::string &name)
    {
      for (const ColumnDescription &column : statistics_columns())
        if (column.name == name)
          return column;
      AssertThrow(false,
                  dealii::ExcMessage("The statistics column '" + name +
                                     "' has no documentation."));
      return statistics_columns().front();
    }



    std::string
    output_documentation(const std::vector<std::string> &columns)
    {
      std::ostringstream text;
      text << "# The files of this output directory\n\n"
           << "## statistics.csv\n\n"
           << "One row per accepted time step, from t = 0; rows fall "
              "exactly at the end of the compression and of the hold. "
              "Forces, areas and volumes are of the whole sample, also "
              "where only an octant or the axisymmetric half-plane is "
              "computed.\n\n"
           << "| column | unit | meaning |\n| --- | --- | --- |\n";
      for (const std::string &name : columns)
        {
          const ColumnDescription &column = describe_column(name);
          text << "| `" << column.name << "` | " << column.unit << " | "
               << column.meaning << " |\n";
        }
      text << "\n## Other files\n\n"
           << "- `von_mises_cells.csv`: the von Mises stress q = sqrt(3/2 "
              "dev(sigma):dev(sigma)) [Pa] of each cell at the last field "
              "output, one row per cell with the current position of its "
              "centre (x, y[, z] in m; axisymmetric: r, z); the solid's is "
              "the mean over the cell at the cell's deformed centre, the "
              "fluid's adds the cell's mean level set (negative in the "
              "sample).\n"
           << "- `solution.pvd`, `solution_NNNN.pvtu` (or `.xdmf` and "
              "`.h5`): the fields for ParaView.\n"
           << "- `parameters.prm`, `parameters.json`: every parameter of "
              "the run with its value, defaults included; `spheroid "
              "parameters.prm` runs it again.\n"
           << "- `log.txt`: what the run printed on the screen.\n";
      return text.str();
    }
  } // namespace IO
} // namespace Spheroid
