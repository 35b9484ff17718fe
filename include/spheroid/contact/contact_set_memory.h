#ifndef spheroid_contact_contact_set_memory_h
#define spheroid_contact_contact_set_memory_h

#include <deal.II/base/point.h>

#include <deal.II/numerics/rtree.h>

#include <optional>
#include <utility>
#include <vector>

namespace Spheroid
{
  namespace Contact
  {
    /**
     * The points of a surface that one plate pushed or left free at the end
     * of the last time step, to recall for the points of the next step's
     * surface by proximity.  An Eulerian surface has no material points to
     * carry the active set from one step to the next; the nearest point of
     * the last step's surface stands in for one.
     */
    template <int dim>
    class ContactSetMemory
    {
    public:
      ContactSetMemory() = default;
      // The search tree refers to the stored points.
      ContactSetMemory(const ContactSetMemory &) = delete;
      ContactSetMemory &
      operator=(const ContactSetMemory &) = delete;

      /// Forgets what was stored and stores @p points with whether each
      /// was @p pushed.
      void
      remember(std::vector<dealii::Point<dim>> points,
               std::vector<bool>               pushed);

      /// Whether the stored point nearest to @p x was pushed, if one lies
      /// within @p radius of it.
      std::optional<bool>
      recall(const dealii::Point<dim> &x, const double radius) const;

      void
      clear();

      /// The stored points, and whether each was pushed (for checkpoints:
      /// remember() them again to restore the memory).
      const std::vector<dealii::Point<dim>> &
      stored_points() const
      {
        return points;
      }
      const std::vector<bool> &
      stored_pushed() const
      {
        return pushed;
      }

    private:
      using Tree = decltype(dealii::pack_rtree_of_indices(
        std::declval<const std::vector<dealii::Point<dim>> &>()));

      std::vector<dealii::Point<dim>> points;
      std::vector<bool>               pushed;
      std::optional<Tree>             tree;
    };
  } // namespace Contact
} // namespace Spheroid

#endif
