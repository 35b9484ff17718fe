#ifndef spheroid_core_model_registry_h
#define spheroid_core_model_registry_h

#include <deal.II/base/parameter_handler.h>

#include <spheroid/core/physics_model.h>
#include <spheroid/core/simulation_context.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace Spheroid
{
  /**
   * The physics models by the name that the top-level entry "Model" takes.
   * Each model registers itself from its own source file (a static
   * ModelRegistration object), so the simulator creates a model by name
   * without knowing any: a new model is one new source file and its
   * registration.
   */
  class ModelRegistry
  {
  public:
    template <int dim>
    using Factory = std::function<
      std::unique_ptr<PhysicsModel<dim>>(const SimulationContext<dim> &,
                                         dealii::ParameterHandler &)>;

    struct Entry
    {
      std::string name;
      /// Half a sentence for the help text of "Model".
      std::string description;
      /// Declares the model's own subsections.
      std::function<void(dealii::ParameterHandler &)> declare_parameters;
      /// The entries of subsection Material that the model uses.
      std::vector<std::string> material_entries;
      Factory<2>               create_2d;
      Factory<3>               create_3d;
    };

    static void
    add(Entry entry);

    /// The registered models, in alphabetical order.
    static const std::vector<Entry> &
    models();

    /// The model called @p name; an error naming the entry "Model" if there
    /// is none.
    static const Entry &
    find(const std::string &name);

    /// Declares every registered model's parameters.
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    template <int dim>
    static std::unique_ptr<PhysicsModel<dim>>
    create(const std::string            &name,
           const SimulationContext<dim> &context,
           dealii::ParameterHandler     &prm);
  };



  /**
   * Registers the model class @p Model (a PhysicsModel<dim> for dim 2 and 3
   * with a constructor (context, prm) and a static declare_parameters(prm))
   * when the library is loaded:
   *
   *   const ModelRegistration<SolidModel> registration("solid", "...", {...});
   */
  template <template <int> class Model>
  struct ModelRegistration
  {
    ModelRegistration(const std::string              &name,
                      const std::string              &description,
                      const std::vector<std::string> &material_entries)
    {
      ModelRegistry::add(
        {name,
         description,
         &Model<3>::declare_parameters,
         material_entries,
         [](const SimulationContext<2> &context,
            dealii::ParameterHandler &prm) -> std::unique_ptr<PhysicsModel<2>> {
           return std::make_unique<Model<2>>(context, prm);
         },
         [](const SimulationContext<3> &context,
            dealii::ParameterHandler &prm) -> std::unique_ptr<PhysicsModel<3>> {
           return std::make_unique<Model<3>>(context, prm);
         }});
    }
  };
} // namespace Spheroid

#endif
