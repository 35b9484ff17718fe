#include <deal.II/base/exceptions.h>

#include <spheroid/core/model_registry.h>

#include <algorithm>

namespace Spheroid
{
  namespace
  {
    /// Built on first use, so registrations from any source file's static
    /// initialisation find it.
    std::vector<ModelRegistry::Entry> &
    registered_models()
    {
      static std::vector<ModelRegistry::Entry> models;
      return models;
    }
  } // namespace



  void
  ModelRegistry::add(Entry entry)
  {
    auto &models = registered_models();
    AssertThrow(
      std::none_of(models.begin(),
                   models.end(),
                   [&](const Entry &e) { return e.name == entry.name; }),
      dealii::ExcMessage("Two models are registered as " + entry.name + "."));
    models.push_back(std::move(entry));
    std::sort(models.begin(), models.end(), [](const Entry &a, const Entry &b) {
      return a.name < b.name;
    });
  }



  const std::vector<ModelRegistry::Entry> &
  ModelRegistry::models()
  {
    return registered_models();
  }



  const ModelRegistry::Entry &
  ModelRegistry::find(const std::string &name)
  {
    for (const Entry &entry : registered_models())
      if (entry.name == name)
        return entry;
    std::string known;
    for (const Entry &entry : registered_models())
      known += (known.empty() ? "" : ", ") + entry.name;
    AssertThrow(false,
                dealii::ExcMessage("Model = " + name +
                                   ": no such model; the models are " + known +
                                   "."));
    return registered_models().front();
  }



  void
  ModelRegistry::declare_parameters(dealii::ParameterHandler &prm)
  {
    for (const Entry &entry : registered_models())
      entry.declare_parameters(prm);
  }



  template <>
  std::unique_ptr<PhysicsModel<2>>
  ModelRegistry::create<2>(const std::string          &name,
                           const SimulationContext<2> &context,
                           dealii::ParameterHandler   &prm)
  {
    return find(name).create_2d(context, prm);
  }



  template <>
  std::unique_ptr<PhysicsModel<3>>
  ModelRegistry::create<3>(const std::string          &name,
                           const SimulationContext<3> &context,
                           dealii::ParameterHandler   &prm)
  {
    return find(name).create_3d(context, prm);
  }
} // namespace Spheroid
