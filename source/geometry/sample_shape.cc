#include <deal.II/base/exceptions.h>

#include <spheroid/geometry/sample_shape.h>

#include <algorithm>

namespace Spheroid
{
  namespace Geometry
  {
    template <int dim>
    void
    SampleShape<dim>::create_coarse_mesh(dealii::Triangulation<dim> &) const
    {
      AssertThrow(false, dealii::ExcInternalError());
    }



    template <int dim>
    void
    SampleShape<dim>::set_manifold_ids(dealii::Triangulation<dim> &) const
    {}



    template <int dim>
    void
    SampleShape<dim>::attach_manifolds(dealii::Triangulation<dim> &) const
    {}



    namespace
    {
      /// Built on first use, so registrations from any source file's static
      /// initialisation find it.
      std::vector<ShapeRegistry::Entry> &
      registered_shapes()
      {
        static std::vector<ShapeRegistry::Entry> shapes;
        return shapes;
      }

      const ShapeRegistry::Entry &
      find_shape(const std::string &name)
      {
        for (const ShapeRegistry::Entry &entry : registered_shapes())
          if (std::find(entry.names.begin(), entry.names.end(), name) !=
              entry.names.end())
            return entry;
        AssertThrow(false,
                    dealii::ExcMessage("Geometry/Shape = " + name +
                                       ": no such shape."));
        return registered_shapes().front();
      }
    } // namespace



    void
    ShapeRegistry::add(Entry entry)
    {
      auto &shapes = registered_shapes();
      shapes.push_back(std::move(entry));
      std::sort(shapes.begin(),
                shapes.end(),
                [](const Entry &a, const Entry &b) {
                  return a.names.front() < b.names.front();
                });
    }



    const std::vector<ShapeRegistry::Entry> &
    ShapeRegistry::shapes()
    {
      return registered_shapes();
    }



    void
    ShapeRegistry::declare_parameters(dealii::ParameterHandler &prm)
    {
      std::string names, help = "Shape of the sample at rest:";
      for (const Entry &entry : registered_shapes())
        {
          help += (names.empty() ? " " : "; ") + entry.names.front();
          if (entry.names.size() > 1)
            {
              help += " (2D:";
              for (unsigned int i = 1; i < entry.names.size(); ++i)
                help += " " + entry.names[i];
              help += ")";
            }
          help += ", " + entry.help;
          for (const std::string &name : entry.names)
            names += (names.empty() ? "" : "|") + name;
        }
      prm.declare_entry("Shape",
                        "sphere",
                        dealii::Patterns::Selection(names),
                        help + ". In 2D the 3D names are accepted as "
                               "synonyms.");
      for (const Entry &entry : registered_shapes())
        entry.declare_parameters(prm);
    }



    template <>
    std::unique_ptr<SampleShape<2>>
    ShapeRegistry::create<2>(const std::string        &name,
                             const ShapeFrame         &frame,
                             dealii::ParameterHandler &prm)
    {
      return find_shape(name).create_2d(frame, prm);
    }



    template <>
    std::unique_ptr<SampleShape<3>>
    ShapeRegistry::create<3>(const std::string        &name,
                             const ShapeFrame         &frame,
                             dealii::ParameterHandler &prm)
    {
      return find_shape(name).create_3d(frame, prm);
    }



    template class SampleShape<2>;
    template class SampleShape<3>;
  } // namespace Geometry
} // namespace Spheroid
