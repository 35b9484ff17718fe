#include <spheroid/contact/contact_set_memory.h>

#include <boost/geometry/index/rtree.hpp>

#include <iterator>

namespace Spheroid
{
  namespace Contact
  {
    template <int dim>
    void
    ContactSetMemory<dim>::remember(std::vector<dealii::Point<dim>> new_points,
                                    std::vector<bool>               new_pushed)
    {
      // The tree refers to the old container: drop it first.
      tree.reset();
      points = std::move(new_points);
      pushed = std::move(new_pushed);
      if (!points.empty())
        tree.emplace(dealii::pack_rtree_of_indices(points));
    }



    template <int dim>
    std::optional<bool>
    ContactSetMemory<dim>::recall(const dealii::Point<dim> &x,
                                  const double              radius) const
    {
      if (!tree)
        return {};
      std::vector<unsigned int> nearest;
      tree->query(boost::geometry::index::nearest(x, 1),
                  std::back_inserter(nearest));
      if (nearest.empty() || points[nearest[0]].distance(x) > radius)
        return {};
      return pushed[nearest[0]];
    }



    template <int dim>
    void
    ContactSetMemory<dim>::clear()
    {
      tree.reset();
      points.clear();
      pushed.clear();
    }



    template class ContactSetMemory<2>;
    template class ContactSetMemory<3>;
  } // namespace Contact
} // namespace Spheroid
