#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <spheroid/core/checkpoint.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace Spheroid
{
  using namespace dealii;
  namespace fs = std::filesystem;

  namespace
  {
    /// Identifies the file and its layout; a new layout gets a new number.
    const std::string state_format = "spheroid checkpoint 1";

    /// What the state file holds, in this order.
    struct StateFile
    {
      std::string                        format;
      unsigned int                       n_ranks = 0;
      std::map<std::string, std::string> parameters;
      RunState                           run_state;
      std::vector<std::string>           rank_states;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &format &n_ranks &parameters &run_state &rank_states;
      }
    };

    bool
    is_complete(const fs::path &checkpoint)
    {
      return fs::exists(checkpoint / "state") &&
             fs::exists(checkpoint / "mesh");
    }
  } // namespace



  Checkpoint::Checkpoint(const std::string &output_directory,
                         const MPI_Comm     mpi_communicator)
    : directory(output_directory)
    , mpi_communicator(mpi_communicator)
  {}



  std::optional<std::string>
  Checkpoint::find() const
  {
    for (const char *name : {"checkpoint", "checkpoint.old"})
      if (is_complete(fs::path(directory) / name))
        return (fs::path(directory) / name).string();
    return std::nullopt;
  }



  void
  Checkpoint::remove_all() const
  {
    if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
      for (const char *name :
           {"checkpoint", "checkpoint.old", "checkpoint.tmp"})
        fs::remove_all(fs::path(directory) / name);
    MPI_Barrier(mpi_communicator);
  }



  std::string
  Checkpoint::begin_writing() const
  {
    const fs::path temporary = fs::path(directory) / "checkpoint.tmp";
    if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
      {
        fs::remove_all(temporary);
        fs::create_directories(temporary);
      }
    MPI_Barrier(mpi_communicator);
    return (temporary / "mesh").string();
  }



  void
  Checkpoint::finish_writing(
    const RunState                           &run_state,
    const std::map<std::string, std::string> &parameters,
    const std::string                        &rank_state) const
  {
    const std::vector<std::string> rank_states =
      Utilities::MPI::gather(mpi_communicator, rank_state, 0);
    std::string error;
    if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
      {
        const fs::path temporary = fs::path(directory) / "checkpoint.tmp";
        const fs::path current   = fs::path(directory) / "checkpoint";
        const fs::path previous  = fs::path(directory) / "checkpoint.old";
        StateFile      state{state_format,
                        Utilities::MPI::n_mpi_processes(mpi_communicator),
                        parameters,
                        run_state,
                        rank_states};
        const std::vector<char> bytes = Utilities::pack(state);
        {
          std::ofstream out(temporary / "state", std::ios::binary);
          out.write(bytes.data(), bytes.size());
          out.close();
          if (!out)
            error = "Cannot write the checkpoint in " + temporary.string() +
                    " (disk full?).";
        }
        if (error.empty())
          {
            std::error_code code;
            fs::remove_all(previous);
            if (fs::exists(current))
              fs::rename(current, previous, code);
            if (!code)
              fs::rename(temporary, current, code);
            if (code)
              error = "Cannot put the checkpoint in place in " + directory +
                      ": " + code.message();
            fs::remove_all(previous);
          }
      }
    error = Utilities::MPI::broadcast(mpi_communicator, error, 0);
    AssertThrow(error.empty(), ExcMessage(error));
  }



  Checkpoint::Contents
  Checkpoint::read(const std::string &checkpoint) const
  {
    std::ifstream in(fs::path(checkpoint) / "state", std::ios::binary);
    AssertThrow(in,
                ExcMessage("Resume computation: cannot read the checkpoint " +
                           checkpoint + "/state."));
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    StateFile               state;
    try
      {
        state = Utilities::unpack<StateFile>(bytes);
      }
    catch (...)
      {
        AssertThrow(false,
                    ExcMessage("Resume computation: the checkpoint " +
                               checkpoint +
                               " is damaged or of another program version; "
                               "set Resume computation = false to start "
                               "afresh."));
      }
    AssertThrow(state.format == state_format,
                ExcMessage("Resume computation: the checkpoint " + checkpoint +
                           " is of another program version; set Resume "
                           "computation = false to start afresh."));
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(mpi_communicator);
    AssertThrow(state.n_ranks == n_ranks,
                ExcMessage("Resume computation: the checkpoint in " +
                           checkpoint + " was written by " +
                           std::to_string(state.n_ranks) +
                           " MPI ranks; resume it on as many (this run has " +
                           std::to_string(n_ranks) + ")."));
    Contents contents;
    contents.run_state  = state.run_state;
    contents.parameters = state.parameters;
    contents.rank_state =
      state.rank_states[Utilities::MPI::this_mpi_process(mpi_communicator)];
    contents.mesh_file = (fs::path(checkpoint) / "mesh").string();
    return contents;
  }



  std::map<std::string, std::string>
  flattened_parameters(const ParameterHandler &prm)
  {
    // The short PRM form is "subsection NAME", "set NAME = VALUE" and "end"
    // lines, one entry a line.
    std::ostringstream text;
    prm.print_parameters(text, ParameterHandler::ShortPRM);
    std::istringstream                 lines(text.str());
    std::map<std::string, std::string> entries;
    std::vector<std::string>           path;
    for (std::string line; std::getline(lines, line);)
      {
        line = Utilities::trim(line);
        if (line.rfind("subsection ", 0) == 0)
          path.push_back(Utilities::trim(line.substr(11)));
        else if (line == "end")
          path.pop_back();
        else if (line.rfind("set ", 0) == 0)
          {
            const std::size_t equal = line.find('=');
            std::string       name = Utilities::trim(line.substr(4, equal - 4));
            for (auto p = path.rbegin(); p != path.rend(); ++p)
              name = *p + "/" + name;
            entries[name] = Utilities::trim(line.substr(equal + 1));
          }
      }
    return entries;
  }



  void
  check_resumable(const std::map<std::string, std::string> &saved,
                  const std::map<std::string, std::string> &current)
  {
    const auto may_change = [](const std::string &name) {
      for (const char *prefix : {"Time stepping/",
                                 "Output/",
                                 "Checkpointing/",
                                 "Resume computation",
                                 "Output directory",
                                 "Loading/End time"})
        if (name.rfind(prefix, 0) == 0)
          return true;
      return false;
    };
    for (const auto &[name, value] : current)
      {
        if (may_change(name))
          continue;
        const auto        old = saved.find(name);
        const std::string old_value =
          (old == saved.end() ? std::string("(not an entry then)") :
                                old->second);
        AssertThrow(old_value == value,
                    ExcMessage("Resume computation: the checkpoint was "
                               "written with " +
                               name + " = " + old_value + ", this file has " +
                               value +
                               "; restore it, or set Resume computation = "
                               "false to start afresh."));
      }
  }
} // namespace Spheroid
