#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <spheroid/core/model_registry.h>
#include <spheroid/fit/fit_parameters.h>

#include <algorithm>

namespace Spheroid
{
  namespace Fit
  {
    std::string
    subsection_of(const std::string &entry)
    {
      return entry == "Surface tension" ? "Physics" : "Material";
    }



    void
    FitParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Fit");
      prm.declare_entry(
        "Measured data",
        "",
        Anything(),
        "A CSV file of the measured curve; set, it makes the run a fit of "
        "the Parameters to it.  Either the columns of statistics.csv "
        "(time [s], force [N], optionally height [m]; the plates follow "
        "subsection Loading) or a CellScale Microsquisher export (Time "
        "(ms), Force (uN), Tip Displacement (um), Current Size (um); the "
        "upper plate follows the measured tip travel from the first row, "
        "taken as first contact).  A fusion curve has the columns time [s] "
        "and neck_radius or length [m] (see Measured column).");
      prm.declare_entry(
        "Measured column",
        "automatic",
        Selection("automatic|force|neck_radius|length"),
        "The statistics.csv column that the Measured data give beside time: "
        "automatic takes neck_radius if the file has that column, else "
        "length, else force.  neck_radius and length are a fusion's "
        "(Geometry/Shape = doublet).");
      prm.declare_entry(
        "Parameters",
        "Young's modulus, Alpha, Relaxation time",
        List(Selection("Young's modulus|Alpha|Relaxation time|Beta|"
                       "Remodelling time|Surface tension")),
        "The entries to fit, comma separated: of subsection Material (Beta "
        "and Remodelling time for the fluid only) and Physics/Surface "
        "tension (a fusion's); their values in the file are the starting "
        "point.");
      prm.declare_entry("Fit height",
                        "false",
                        Bool(),
                        "Also fit the height curve (the data need a height "
                        "column), each curve weighted by its noise level.");
      prm.declare_entry("Force noise",
                        "0",
                        Double(0),
                        "Standard deviation of the force measurement [N]; "
                        "0: estimated from the scatter of the data about a "
                        "local straight line (always so for a fusion's "
                        "neck radius or length).");
      prm.declare_entry("Height noise",
                        "0",
                        Double(0),
                        "Standard deviation of the height measurement [m]; "
                        "0: estimated from the data like the force's.");
      prm.declare_entry("Maximum iterations",
                        "50",
                        Integer(1),
                        "Iterations of the Levenberg-Marquardt method.");
      prm.declare_entry(
        "Ranks per forward run",
        "1",
        Integer(1),
        "MPI ranks that compute one forward run together; with more ranks "
        "the runs of one Jacobian (one per parameter and direction) are "
        "computed concurrently, in groups of this size.");
      prm.declare_entry(
        "Derivatives",
        "automatic",
        Selection("automatic|finite differences"),
        "How the Jacobian is computed: automatic takes the model's exact "
        "sensitivities where it has them (the solid: one forward run "
        "with one more back-substitution per parameter and step) and central differences of forward runs "
        "elsewhere; finite differences always takes the latter.");
      prm.declare_entry(
        "Confidence intervals",
        "linearised",
        Selection("linearised|profile likelihood"),
        "The 95 % intervals of fit.csv: linearised (value -+ t times the "
        "standard error, from the Jacobian at the optimum) or profile "
        "likelihood (for each parameter the values at which the others, "
        "fitted again, raise the sum of squares by the same threshold; "
        "asymmetric where the model is strongly nonlinear, at the cost of "
        "a fit of the others for each trial value).");
      prm.leave_subsection();
    }



    void
    FitParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      const ModelRegistry::Entry &model = ModelRegistry::find(prm.get("Model"));
      prm.enter_subsection("Fit");
      measured_data   = dealii::Utilities::trim(prm.get("Measured data"));
      measured_column = prm.get("Measured column");
      parameters =
        dealii::Utilities::split_string_list(prm.get("Parameters"), ',');
      fit_height     = prm.get_bool("Fit height");
      force_noise    = prm.get_double("Force noise");
      height_noise   = prm.get_double("Height noise");
      max_iterations = prm.get_integer("Maximum iterations");
      ranks_per_run  = prm.get_integer("Ranks per forward run");
      profile_intervals =
        (prm.get("Confidence intervals") == "profile likelihood");
      exact_derivatives = (prm.get("Derivatives") == "automatic");
      prm.leave_subsection();
      if (!active())
        return;

      AssertThrow(!parameters.empty(),
                  dealii::ExcMessage("Fit/Parameters: name at least one "
                                     "Material entry to fit."));
      for (auto p = parameters.begin(); p != parameters.end(); ++p)
        AssertThrow(std::find(p + 1, parameters.end(), *p) == parameters.end(),
                    dealii::ExcMessage("Fit/Parameters: " + *p +
                                       " is named twice."));
      for (const std::string &name : parameters)
        if (subsection_of(name) == "Material" &&
            std::find(model.material_entries.begin(),
                      model.material_entries.end(),
                      name) == model.material_entries.end())
          {
            std::string users;
            for (const ModelRegistry::Entry &other : ModelRegistry::models())
              if (std::find(other.material_entries.begin(),
                            other.material_entries.end(),
                            name) != other.material_entries.end())
                users += (users.empty() ? "" : " and ") + other.name;
            AssertThrow(false,
                        dealii::ExcMessage(
                          "Fit/Parameters: " + name +
                          (users.empty() ?
                             " is not an entry of subsection Material." :
                             " belongs to the " + users + " model; the " +
                               model.name + " model does not use it.")));
          }
      prm.enter_subsection("Material");
      const bool prony =
        !dealii::Utilities::trim(prm.get("Prony series")).empty();
      prm.leave_subsection();
      for (const std::string name : {"Alpha", "Relaxation time"})
        AssertThrow(!prony ||
                      std::find(parameters.begin(), parameters.end(), name) ==
                        parameters.end(),
                    dealii::ExcMessage("Fit/Parameters: " + std::string(name) +
                                       " has no effect with Material/Prony "
                                       "series set; fit Young's modulus only "
                                       "or clear the Prony series."));
    }
  } // namespace Fit
} // namespace Spheroid
