// The elastic tensors continued outside the sample.
//
// The tensors are fields on the whole box, but only the sample's values
// mean anything.  If the ambient nodes kept the tensors at rest, the fields
// would jump at the surface, and the transport would carry that jump with
// the moving surface and smear it, a little every step, into the sample.
// So after each step every node outside the sample takes the tensors of the
// nearest sample node of a cut cell: a constant continuation along the
// surface's normal, as level-set methods do for the velocity.

#include <deal.II/base/mpi.h>
#include <deal.II/numerics/rtree.h>

#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/fluid_model.h>

#include <algorithm>
#include <limits>
#include <map>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    template <int dim>
    void
    FluidModel<dim>::extend_tensors(ScalarFields &f) const
    {
      TimerOutput::Scope scope(context.timer, "tensor extension");
      const MPI_Comm     comm         = context.mpi_communicator;
      const bool         axisymmetric = context.geometry.is_axisymmetric();

      // The tensor fields one after the other: in-plane components of A1,
      // of B, then (axisymmetric) the two hoop components.
      std::vector<Vector *> tensor_fields;
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        tensor_fields.push_back(&f.maxwell[c]);
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        tensor_fields.push_back(&f.total[c]);
      if (axisymmetric)
        {
          tensor_fields.push_back(&f.maxwell_hoop);
          tensor_fields.push_back(&f.total_hoop);
        }
      const unsigned int n_fields = tensor_fields.size();

      // The sample's vertices of the cells the surface cuts, each listed by
      // the rank that owns it (its cut cells may be ghosts there).
      std::map<types::global_dof_index, Point<dim>> sources;
      for (const auto &cell :
           scalar_space.dof_handler().active_cell_iterators())
        if (!cell->is_artificial())
          {
            const auto [lowest, highest] = vertex_range<dim>(cell, f.level_set);
            if (!(lowest < 0 && highest >= 0))
              continue;
            for (const unsigned int v : cell->vertex_indices())
              {
                const types::global_dof_index dof =
                  cell->vertex_dof_index(v, 0);
                if (scalar_space.owned().is_element(dof) &&
                    f.level_set(dof) < 0)
                  sources.emplace(dof, cell->vertex(v));
              }
          }
      // Every rank needs all of them: position, then the tensors.
      std::vector<double> packed;
      packed.reserve(sources.size() * (dim + n_fields));
      for (const auto &[dof, x] : sources)
        {
          for (unsigned int d = 0; d < dim; ++d)
            packed.push_back(x[d]);
          for (const Vector *field : tensor_fields)
            packed.push_back((*field)(dof));
        }
      std::vector<Point<dim>> points;
      std::vector<double>     values;
      for (const std::vector<double> &part :
           Utilities::MPI::all_gather(comm, packed))
        for (std::size_t k = 0; k < part.size(); k += dim + n_fields)
          {
            Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = part[k + d];
            points.push_back(x);
            values.insert(values.end(),
                          part.begin() + k + dim,
                          part.begin() + k + dim + n_fields);
          }
      if (points.empty())
        return;

      const auto          tree = pack_rtree_of_indices(points);
      std::vector<Vector> extended(n_fields);
      for (unsigned int k = 0; k < n_fields; ++k)
        {
          extended[k].reinit(scalar_space.owned(), comm);
          extended[k] = *tensor_fields[k];
        }
      // On a structured mesh a node often has several nearest sources at
      // the same distance: they are averaged, so that the result does not
      // depend on the order of the points (nor on the partition).
      std::vector<std::size_t> nearest;
      for (const auto &[dof, x] : scalar_space.owned_dof_positions())
        if (f.level_set(dof) >= 0)
          {
            nearest.clear();
            tree.query(boost::geometry::index::nearest(x, 8),
                       std::back_inserter(nearest));
            double closest = std::numeric_limits<double>::max();
            for (const std::size_t j : nearest)
              closest = std::min(closest, x.distance(points[j]));
            std::vector<double> mean(n_fields, 0.);
            unsigned int        n_closest = 0;
            for (const std::size_t j : nearest)
              if (x.distance(points[j]) <= closest * (1 + 1e-10))
                {
                  ++n_closest;
                  for (unsigned int k = 0; k < n_fields; ++k)
                    mean[k] += values[j * n_fields + k];
                }
            for (unsigned int k = 0; k < n_fields; ++k)
              extended[k](dof) = mean[k] / n_closest;
          }
      for (unsigned int k = 0; k < n_fields; ++k)
        {
          extended[k].compress(VectorOperation::insert);
          scalar_space.constraints().distribute(extended[k]);
          *tensor_fields[k] = extended[k];
        }
    }



    template class FluidModel<2>;
    template class FluidModel<3>;
  } // namespace Fluid
} // namespace Spheroid
